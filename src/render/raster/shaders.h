#pragma once
// GLSL 4.30 core sources of the raster passes (lighting model: docs/RENDERING.md,
// "Raster renderer"). Two colour passes draw the same surfaces:
// - beauty (multisampled): target 0 = lit RGBA, A = 1 on geometry and 0 where nothing is (the
//   clear), so the MSAA resolve gives coverage (the sky is added behind on the CPU);
// - AOVs (one sample per pixel, at its centre): target 0 = world normal facing the camera (RGB)
//   and view-axis depth (A), target 1 = albedo (RGB) and A = 1 where a surface was hit.
#include <string>

namespace iamatree::render::raster {

enum class Pass { Beauty, Aovs };
enum class Surface { Mesh, Leaf };  // bark + ground + performers; instanced leaf billboards

std::string surface_vertex_shader(Surface surface);  // also the shadow pass
std::string surface_fragment_shader(Surface surface, Pass pass);
std::string shadow_fragment_shader(Surface surface);  // depth only; leaves alpha-tested

}  // namespace iamatree::render::raster
