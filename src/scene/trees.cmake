# [[tree]] tables of scene files (owned by the simulation part; docs/SCENES.md "Trees").
target_sources(iat_scene PRIVATE ${CMAKE_CURRENT_LIST_DIR}/tree_spec.cpp)
