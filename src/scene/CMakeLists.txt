# Scene description + FrameGeometry: pure data; knows nothing of motion, descriptors or sim.
iat_add_module(scene
  DEPS iamatree::color iamatree::core)
include(trees.cmake OPTIONAL)      # [[tree]] tables (tree_spec.cpp)
include(rendering.cmake OPTIONAL)  # camera, lights, materials, render settings, scene file loader
