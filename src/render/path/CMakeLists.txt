# Sees only scene/ (FrameGeometry + description), never motion/descriptors/mapping/sim.
iat_add_module(render_path
  DEPS iamatree::scene iamatree::image iamatree::color iamatree::core
  PRIVATE_DEPS embree TBB::tbb)
