# motion -> descriptors -> mapping -> sim -> FrameGeometry for the trees of a scene.
iat_add_module(pipeline
  DEPS iamatree::sim iamatree::mapping iamatree::descriptors iamatree::motion iamatree::scene
       iamatree::color iamatree::core)
