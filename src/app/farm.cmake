# `iamatree clip` and `iamatree farm`: video clips of rendered frames, Slurm job sets.
target_sources(iamatree PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_clip.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_farm.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_slurm.cpp)
target_link_libraries(iamatree PRIVATE iamatree::video)
