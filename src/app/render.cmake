# Helpers of `iamatree render` / `export` (progress reporting, default scene, exporters).
target_sources(iamatree PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_common.cpp)
# The default scene (scenes/figure1.toml) is found in the source tree the binary was built from.
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/render_common.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# Until the path tracer and the simulation pipeline are implemented, `render`/`export` only
# register their options (so the binary links for everyone meanwhile).
if(EXISTS ${PROJECT_SOURCE_DIR}/src/render/path/renderer.cpp AND
   EXISTS ${PROJECT_SOURCE_DIR}/src/pipeline/scene_animation.cpp AND
   EXISTS ${PROJECT_SOURCE_DIR}/src/scene/tree_spec.cpp)
  target_sources(iamatree PRIVATE ${CMAKE_CURRENT_LIST_DIR}/exporters.cpp)
  set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/cmd_render.cpp ${CMAKE_CURRENT_LIST_DIR}/cmd_export.cpp
    APPEND PROPERTY COMPILE_DEFINITIONS IAT_RENDER_READY=1)
endif()
