# Tests for src/render/raster/ (`ctest -R render_raster`). GL tests skip, with a message, only
# when no GL context at all can be made on this machine (raster_test_support.h).
iat_add_tests(render_raster
  SOURCES raster_scene_test.cpp camera_projection_test.cpp raster_vs_path_test.cpp
          raster_cli_test.cpp performer_render_test.cpp
  DEPS iamatree::render_raster iamatree::render_path iamatree::image iamatree::scene)
