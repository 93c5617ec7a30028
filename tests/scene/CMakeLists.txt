# [[tree]] tables of scene files (suite scene_trees).
iat_add_tests(scene_trees
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tree_spec_test.cpp
  DEPS iamatree::scene)
# Suite scene_rendering: scene files (rendering half), -D overrides, materials, frame ranges,
# output patterns, tessellation.
iat_add_tests(scene_rendering
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/scene_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/frame_range_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/output_pattern_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tessellate_test.cpp
  DEPS iamatree::scene)
# [[performer]] tables and the stick-figure mesh (suite scene_performers).
iat_add_tests(scene_performers
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/performer_spec_test.cpp
  DEPS iamatree::scene)
# [camera] keys, framing and named shots (suite scene_camera).
iat_add_tests(scene_camera
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/camera_move_test.cpp
  DEPS iamatree::scene)
