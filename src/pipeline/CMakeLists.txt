# motion -> descriptors -> mapping -> sim -> FrameGeometry for the trees of a scene.
iat_add_module(pipeline
  SOURCES scene_animation.cpp tree_setup.cpp tree_geometry.cpp performer_animation.cpp
          shutter_states.cpp
          camera_framing.cpp animation_framing.cpp scene_camera.cpp
          motion_options.cpp calibration_sets.cpp frame_count.cpp
          tree_look.cpp
  DEPS iamatree::sim iamatree::mapping iamatree::descriptors iamatree::motion iamatree::scene
       iamatree::color iamatree::core)
