# Mass-spring lattice (RK4), leaf particles, TreeSim stepping, state cache I/O.
iat_add_module(sim
  SOURCES lattice.cpp leaves.cpp tree_sim.cpp frame_record.cpp record_release.cpp cache.cpp
  DEPS iamatree::mapping iamatree::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
