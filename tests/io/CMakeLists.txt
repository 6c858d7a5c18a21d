phosphor_test(io_test SOURCES image_io_test.cpp display_spec_json_test.cpp json_reader_test.cpp LIBS phosphor::io)
