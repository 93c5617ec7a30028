# CLI tests of `iamatree color` and `iamatree palette` (run the real binary).
iat_add_tests(app_color
  SOURCES color_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(iat_app_color_tests iamatree)
target_compile_definitions(iat_app_color_tests PRIVATE
  IAT_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
