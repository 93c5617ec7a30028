# [[tree]] tables of scene files (suite scene_trees).
iat_add_tests(scene_trees
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tree_spec_test.cpp
  DEPS iamatree::scene)
