# `iamatree study make|serve|analyze` (the perception study kit, src/study/).
target_sources(iamatree PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_study.cpp)
target_link_libraries(iamatree PRIVATE iamatree::study)
