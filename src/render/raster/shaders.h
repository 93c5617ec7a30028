#pragma once
// GLSL 4.30 core sources of the raster passes (lighting model: docs/RENDERING.md,
// "Raster renderer"). Every colour pass writes four targets: 0 beauty RGBA (A = 1 on geometry,
// 0 on the sky, so the MSAA resolve gives coverage), 1 world normal, 2 albedo, 3 view-axis depth.
#include <string>

namespace iamatree::render::raster {

std::string sky_vertex_shader();
std::string sky_fragment_shader();
std::string mesh_vertex_shader();  // bark + ground; also the shadow pass with u_shadow_pass
std::string mesh_fragment_shader();
std::string leaf_vertex_shader();  // instanced billboards
std::string leaf_fragment_shader();
std::string shadow_fragment_shader(bool leaf);  // depth only; leaves alpha-tested

}  // namespace iamatree::render::raster
