# Sees only scene/ (FrameGeometry + description), never motion/descriptors/mapping/sim.
# Embree and TBB are private: renderer.h exposes neither.
iat_add_module(render_path
  SOURCES device.cpp camera.cpp lights.cpp bsdf.cpp materials.cpp frame_scene.cpp bark_mesh.cpp performer_shapes.cpp
          integrator.cpp shadow_catcher.cpp
          filter_sampler.cpp render.cpp renderer.cpp
  DEPS iamatree::scene iamatree::image iamatree::color iamatree::core
  PRIVATE_DEPS embree TBB::tbb)
# Flags that leave every result bit as it is but let the compiler inline the per-ray maths:
# no errno for sqrt (sqrtss without a branch to a libm call for negative inputs) and no FP traps
# (branch-free selects, floor without a trap-preserving sequence). Contraction stays off
# (cmake/Warnings.cmake) and the ISA stays x86-64 baseline (no FMA), so no fused multiply-add can
# appear: frames stay bit-identical across farm nodes.
target_compile_options(iat_render_path PRIVATE -fno-math-errno -fno-trapping-math)
