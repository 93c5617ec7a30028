iat_add_module(color
  DEPS iamatree::core)
