# Tests for src/sim/ (one file per unit).
iat_add_tests(sim
  SOURCES lattice_test.cpp leaves_test.cpp tree_sim_test.cpp cache_test.cpp hermite_test.cpp
  DEPS iamatree::sim iamatree::scene)
