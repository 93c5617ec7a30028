iat_add_tests(core
  SOURCES rng_test.cpp error_test.cpp atomic_file_test.cpp input_file_test.cpp toml_reader_test.cpp interrupt_test.cpp
  DEPS iamatree::core)
