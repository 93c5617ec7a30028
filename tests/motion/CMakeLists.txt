# Suites for src/motion/, one per part (iat_motion_bvh_tests, iat_motion_synth_tests, iat_motion_c3d_tests).
# BVH part of the motion module: reader, FK, roles, resampling, CoM, real-capture invariants.
iat_add_tests(motion_bvh
  SOURCES
    bvh_reader_test.cpp
    bvh_fk_test.cpp
    bvh_role_map_test.cpp
    bvh_real_captures_test.cpp
    resample_test.cpp
    center_of_mass_test.cpp
  DEPS iamatree::motion)
target_compile_definitions(iat_motion_bvh_tests PRIVATE IAT_BVH_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/bvh")
# Demo performer + BVH writer (suite motion_synth); the CLI cases run the real binary.
iat_add_tests(motion_synth
  SOURCES synth_test.cpp bvh_writer_test.cpp action_time_test.cpp
  DEPS iamatree::motion iamatree::core)
add_dependencies(iat_motion_synth_tests iamatree)
# C3D reader, gaps and marker sets (suite motion_c3d), and the CLI on malformed C3D (app_c3d).
iat_add_tests(motion_c3d
  SOURCES c3d_reader_test.cpp c3d_motion_test.cpp c3d_shared_test.cpp gap_fill_test.cpp marker_set_test.cpp
    c3d_header_check_test.cpp
  DEPS iamatree::motion)
iat_add_tests(app_c3d
  SOURCES c3d_cli_test.cpp c3d_com_cli_test.cpp
  DEPS iamatree::core iamatree::motion nlohmann_json::nlohmann_json)
add_dependencies(iat_app_c3d_tests iamatree)
