phosphor_test(sim_test SOURCES display_model_test.cpp screen_test.cpp LIBS phosphor::sim)
