# Extra app sources of the simulation area (none yet: cmd_simulate.cpp is listed in CMakeLists.txt).
