# C3D reader, gaps and marker sets (suite motion_c3d), and the CLI on malformed C3D (app_c3d).
iat_add_tests(motion_c3d
  SOURCES c3d_reader_test.cpp c3d_motion_test.cpp c3d_shared_test.cpp gap_fill_test.cpp marker_set_test.cpp
  DEPS iamatree::motion)
iat_add_tests(app_c3d
  SOURCES c3d_cli_test.cpp
  DEPS iamatree::core iamatree::motion nlohmann_json::nlohmann_json)
add_dependencies(iat_app_c3d_tests iamatree)
