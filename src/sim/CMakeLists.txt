iat_add_module(sim
  DEPS iamatree::mapping iamatree::core)
