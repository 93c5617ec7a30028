iat_add_module(motion
  SOURCES motion.cpp
  DEPS iamatree::core)
# Each part of the module lists its own sources (target_sources on iat_motion):
include(bvh.cmake OPTIONAL)    # BVH reader, FK, roles, resampling, CoM, load_motion
include(synth.cmake OPTIONAL)  # demo performer + BVH writer
include(c3d.cmake OPTIONAL)    # C3D reader, marker sets, gaps
