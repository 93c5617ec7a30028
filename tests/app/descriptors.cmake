# CLI tests of `analyze` and `calibrate` (run the real binary).
iat_add_tests(app_descriptors
  SOURCES descriptors_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json)
add_dependencies(iat_app_descriptors_tests iamatree)
