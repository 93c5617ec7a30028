# Tests for src/pipeline/ (one file per unit).
iat_add_tests(pipeline
  SOURCES tree_geometry_test.cpp scene_animation_test.cpp performer_animation_test.cpp
          shutter_states_test.cpp
          camera_framing_test.cpp
          tree_look_test.cpp frame_release_test.cpp
  DEPS iamatree::pipeline)
