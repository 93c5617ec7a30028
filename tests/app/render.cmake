# CLI tests of `iamatree render` and `iamatree export` (small renders, bad input, exports).
iat_add_tests(app_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_render_tests iamatree)
