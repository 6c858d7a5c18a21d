phosphor_test(testing_test SOURCES framebuffer_matchers_test.cpp device_example_test.cpp
  LIBS phosphor::testing phosphor::sim phosphor::quantize)
