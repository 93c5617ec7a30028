# Tests for src/mapping/ (one file per unit).
iat_add_tests(mapping
  SOURCES mapping_test.cpp controls_test.cpp scaling_test.cpp
  DEPS iamatree::mapping)
