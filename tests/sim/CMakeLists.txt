# Tests for src/sim/ (one file per unit).
iat_add_tests(sim
  SOURCES lattice_test.cpp leaves_test.cpp tree_sim_test.cpp cache_test.cpp hermite_test.cpp
          control_fields_cache_test.cpp  # every IAT_CONTROL_FIELDS row through cache and lerp
          record_release_test.cpp
  DEPS iamatree::sim iamatree::scene nlohmann_json::nlohmann_json)
