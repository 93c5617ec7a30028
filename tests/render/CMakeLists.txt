# Tests for src/render/path/ (one file per unit). Scenes are built in code (render_fixtures.h).
iat_add_tests(render
  SOURCES light_transport_test.cpp determinism_test.cpp frame_scene_test.cpp bsdf_test.cpp lights_test.cpp camera_test.cpp
          fast_trig_test.cpp filter_sampler_test.cpp sampler_test.cpp film_mode_test.cpp
          motion_blur_test.cpp
          adaptive_sampling_test.cpp bark_mesh_test.cpp
  DEPS iamatree::render_path iamatree::image embree OpenImageIO::OpenImageIO)
add_subdirectory(raster)
# Determinism under load: 50 renders of one frame (threads 1/2/4) with the other core busy give
# byte-identical EXR and PNG files.
add_test(NAME render.determinism_stress
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_stress.sh $<TARGET_FILE:iamatree>
          ${PROJECT_SOURCE_DIR} 50)
set_tests_properties(render.determinism_stress PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS "slow")
