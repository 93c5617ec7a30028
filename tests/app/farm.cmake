# CLI tests of `iamatree clip` (real ffmpeg/ffprobe) and the farm side of `render` and `farm`.
iat_add_tests(app_farm
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/clip_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_farm_tests iamatree)
