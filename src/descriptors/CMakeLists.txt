iat_add_module(descriptors
  SOURCES descriptor_table.cpp
  DEPS iamatree::motion iamatree::core)
