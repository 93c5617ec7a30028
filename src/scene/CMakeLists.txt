# Scene description + FrameGeometry: pure data; knows nothing of motion, descriptors or sim.
iat_add_module(scene
  DEPS iamatree::color iamatree::core)
