iat_add_module(motion
  SOURCES motion.cpp
  DEPS iamatree::core)
