iat_add_module(mapping
  DEPS iamatree::descriptors iamatree::core)
