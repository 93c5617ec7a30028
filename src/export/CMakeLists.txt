# One frame's geometry, camera and lights for other renderers (OBJ + MTL for Blender & co.,
# Embree XML + .ecs for Embree's pathtracer tutorial). Used by `iamatree export` and by
# bench/render_anchor.
iat_add_module(export
  SOURCES exporters.cpp
  DEPS iamatree::scene iamatree::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
