# `iamatree compare` and its helpers (metrics per domain, conditions, the render subprocess).
target_sources(iamatree PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cmd_compare.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compare_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compare_conditions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compare_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/subprocess.cpp)
