# CLI tests of `iamatree compare` (image mode JSON and errors, scene mode on a tiny scene).
iat_add_tests(app_compare
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/compare_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(iat_app_compare_tests iamatree)
