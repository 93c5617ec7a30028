# Tests for src/render/path/ (one file per unit). Scenes are built in code (render_fixtures.h).
iat_add_tests(render
  SOURCES light_transport_test.cpp determinism_test.cpp frame_scene_test.cpp bsdf_test.cpp lights_test.cpp camera_test.cpp
          fast_trig_test.cpp filter_sampler_test.cpp sampler_test.cpp
  DEPS iamatree::render_path iamatree::image embree OpenImageIO::OpenImageIO)
add_subdirectory(raster)
