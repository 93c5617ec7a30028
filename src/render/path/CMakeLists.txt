# Sees only scene/ (FrameGeometry + description), never motion/descriptors/mapping/sim.
# Embree and TBB are private: renderer.h exposes neither.
iat_add_module(render_path
  SOURCES device.cpp camera.cpp lights.cpp bsdf.cpp materials.cpp frame_scene.cpp bark_mesh.cpp performer_shapes.cpp
          integrator.cpp shadow_catcher.cpp
          filter_sampler.cpp render.cpp renderer.cpp
  DEPS iamatree::scene iamatree::image iamatree::color iamatree::core
  PRIVATE_DEPS embree TBB::tbb)
