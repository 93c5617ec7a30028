# `iamatree simulate` end to end (suite app_sim).
iat_add_tests(app_sim
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulate_cli_test.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json)
add_dependencies(iat_app_sim_tests iamatree)
