# CLI tests: run the real binary (test_support run_cli). One suite per area.
iat_add_tests(app
  SOURCES main_test.cpp front_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_tests iamatree)
# `iamatree info` CLI tests (BVH part): JSON fields, --pose, malformed fixtures -> exit 2.
iat_add_tests(app_motion
  SOURCES info_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_motion_tests iamatree)
target_compile_definitions(iat_app_motion_tests PRIVATE IAT_BVH_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/bvh")
# CLI tests of `analyze` and `calibrate` (run the real binary).
iat_add_tests(app_descriptors
  SOURCES descriptors_cli_test.cpp scene_options_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json)
add_dependencies(iat_app_descriptors_tests iamatree)
# `iamatree simulate` end to end (suite app_sim).
iat_add_tests(app_sim
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulate_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json)
add_dependencies(iat_app_sim_tests iamatree)
# CLI tests of `iamatree color` and `iamatree palette` (run the real binary).
iat_add_tests(app_color
  SOURCES color_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(iat_app_color_tests iamatree)
target_compile_definitions(iat_app_color_tests PRIVATE
  IAT_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
# CLI tests of `iamatree render` and `iamatree export` (small renders, bad input, exports).
iat_add_tests(app_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/adaptive_cli_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/figure_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_render_tests iamatree)
# `render --camera NAME` and camera keys end to end (suite app_camera).
iat_add_tests(app_camera
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/camera_cli_test.cpp
  DEPS iamatree::core iamatree::image)
add_dependencies(iat_app_camera_tests iamatree)
# `iamatree figure`: two small synth performers, panels at their own timelines' moments, errors.
iat_add_tests(app_figure
  SOURCES figure_command_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json)
add_dependencies(iat_app_figure_tests iamatree)
# CLI tests of `iamatree compare` (image mode JSON and errors, scene mode on a tiny scene).
iat_add_tests(app_compare
  SOURCES compare_cli_test.cpp compare_character_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(iat_app_compare_tests iamatree)
# CLI tests of `iamatree clip` (real ffmpeg/ffprobe) and the farm side of `render` and `farm`.
iat_add_tests(app_farm
  SOURCES clip_cli_test.cpp farm_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_farm_tests iamatree)
# `iamatree check` and render --skip-existing: torn, stale and missing frames, byte-identical
# files, outputs checked before the work, a full disk.
iat_add_tests(app_check
  SOURCES check_cli_test.cpp claim_cli_test.cpp skip_existing_formats_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_check_tests iamatree)
# render --claim's claim files raced by forked workers over pre-planted stale claims (the app's
# claim sources compiled in: the app is an executable, not a module).
iat_add_tests(app_claim
  SOURCES frame_claim_race_test.cpp ${PROJECT_SOURCE_DIR}/src/app/frame_claim.cpp
          ${PROJECT_SOURCE_DIR}/src/app/claim_file.cpp
  DEPS iamatree::core)
# Pauses inside the claim code's race windows (claim_file.h race_window), so workers interleave.
target_compile_definitions(iat_app_claim_tests PRIVATE IAT_CLAIM_RACE_WINDOW_US=3000)
# Inputs that are not regular files (FIFO, device, directory) and inputs over a cost limit
# (duration, film, leaves): exit 2 at once, under a watchdog.
iat_add_tests(app_inputs
  SOURCES input_files_cli_test.cpp cost_limits_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_inputs_tests iamatree)
# `render` with [[performer]] sections (suite app_performer).
iat_add_tests(app_performer
  SOURCES performer_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_performer_tests iamatree)
# simulate -> render --cache (format 3): byte-identical frames, old/broken caches, the size limit.
iat_add_tests(app_cache
  SOURCES cache_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_cache_tests iamatree)
# `render` with motion blur: --shutter, and --cache without shutter states (suite app_blur).
iat_add_tests(app_blur
  SOURCES motion_blur_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_blur_tests iamatree)
