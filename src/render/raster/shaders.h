#pragma once
// GLSL 4.30 core sources of the raster passes (lighting model: docs/RENDERING.md,
// "Raster renderer"). Two colour passes draw the same surfaces:
// - beauty (multisampled): target 0 = lit RGBA, A = 1 on geometry; then the resolve pass
//   averages each pixel's samples, the sky (A = 0) standing in for every sample whose depth
//   is still the cleared far plane, so A becomes the pixel's coverage;
// - AOVs (one sample per pixel, at its centre): target 0 = world normal facing the camera (RGB)
//   and view-axis depth (A), target 1 = albedo (RGB) and A = 1 where a surface was hit.
#include <string>

namespace iamatree::render::raster {

enum class Pass { Beauty, Aovs };
enum class Surface { Mesh, Leaf };  // bark + ground + performers; instanced leaf billboards

std::string sky_vertex_shader();  // one triangle covering the screen
// The resolve of the beauty (`samples` per pixel; 1 = a plain texture) with the sky behind it.
std::string resolve_fragment_shader(int samples);
std::string surface_vertex_shader(Surface surface);  // also the shadow pass
std::string surface_fragment_shader(Surface surface, Pass pass);
std::string shadow_fragment_shader(Surface surface);  // depth only; leaves alpha-tested

}  // namespace iamatree::render::raster
