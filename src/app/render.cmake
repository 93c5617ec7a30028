# Helpers of `iamatree render` / `export` (progress reporting, default scene, exporters).
target_sources(iamatree PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_common.cpp)
# The default scene (scenes/figure1.toml) is found in the source tree the binary was built from.
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/render_common.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_sources(iamatree PRIVATE ${CMAKE_CURRENT_LIST_DIR}/exporters.cpp)
# Farm tasks: chunks of the frame list, Slurm filename tokens, thread count from the allocation.
target_sources(iamatree PRIVATE ${CMAKE_CURRENT_LIST_DIR}/render_chunk.cpp
  ${CMAKE_CURRENT_LIST_DIR}/worker_threads.cpp)
