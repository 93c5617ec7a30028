iat_add_module(core
  SOURCES error.cpp log.cpp atomic_file.cpp input_file.cpp toml_reader.cpp strings.cpp hash.cpp interrupt.cpp plot_files.cpp
  DEPS glm::glm PkgConfig::TOMLPP)
