# `iamatree info` CLI tests (BVH part): JSON fields, --pose, malformed fixtures -> exit 2.
iat_add_tests(app_motion
  SOURCES info_cli_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_motion_tests iamatree)
target_compile_definitions(iat_app_motion_tests PRIVATE IAT_BVH_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/bvh")
