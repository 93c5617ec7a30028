#include "render/raster/shaders.h"

namespace iamatree::render::raster {
namespace {

constexpr const char* kVersion = "#version 430 core\n";

// The material table, looked up once per vertex (flat outputs): an index into uniform arrays
// per fragment is a gather per lane on llvmpipe.
constexpr const char* kMaterialTable = R"glsl(
const int kMaxMaterials = 16;
uniform vec3 u_albedo[kMaxMaterials];
uniform vec3 u_specular[kMaxMaterials];
uniform float u_f0[kMaxMaterials];
uniform float u_shininess[kMaxMaterials];
uniform float u_transmission[kMaxMaterials];
uniform vec3 u_transmission_color[kMaxMaterials];
flat out vec4 v_specular_f0;      // specular colour, Schlick F0
flat out vec4 v_transmission;     // transmission colour, transmission weight
flat out float v_shininess;
void pass_material(int m) {
    v_specular_f0 = vec4(u_specular[m], u_f0[m]);
    v_transmission = vec4(u_transmission_color[m], u_transmission[m]);
    v_shininess = u_shininess[m];
}
)glsl";

// Sun + hemispheric sky, Blinn-Phong with Schlick Fresnel, sun visibility from the shadow map.
constexpr const char* kLighting = R"glsl(
const float kPi = 3.14159265358979;
flat in vec4 v_specular_f0;
flat in vec4 v_transmission;
flat in float v_shininess;
uniform vec3 u_camera_position;
uniform vec3 u_sun_direction;   // towards the sun, unit
uniform vec3 u_sun_irradiance;  // on a plane facing the sun; 0 when the sun is off
uniform vec3 u_sky_up;          // cosine-weighted sky radiance seen by an upward normal
uniform vec3 u_sky_down;        // ... by a downward normal
uniform int u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_world_to_light;  // to [0,1]³ shadow-map coordinates

float sun_visibility(vec3 p) {
    if (u_shadows == 0) return 1.0;
    vec4 s = u_world_to_light * vec4(p, 1.0);
    // Outside the casters' rectangle: lit. Beyond the farthest caster (the ground below): at
    // the far plane, so any caster in front of it shadows it.
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
    s.z = min(s.z, 1.0);
    // One hardware-PCF lookup (linear compare: a 2×2-texel soft edge); texture lookups are
    // among the costliest operations on llvmpipe, and the ground fills half the frame.
    return texture(u_shadow_map, s.xyz);
}

// n: unit normal facing the camera. Thin-walled materials light from both sides.
vec3 shade(vec3 p, vec3 n, vec3 albedo) {
    vec3 v = normalize(u_camera_position - p);
    vec3 l = u_sun_direction;
    float nl = dot(n, l);
    vec3 ambient = albedo * mix(u_sky_down, u_sky_up, 0.5 + 0.5 * n.z);
    float t = v_transmission.w;
    vec3 direct = vec3(0.0);
    if (nl > 0.0) {
        direct = (1.0 - t) * albedo / kPi * nl;
        vec3 h = normalize(l + v);
        float s = v_shininess, f0 = v_specular_f0.w;
        float c = 1.0 - max(dot(v, h), 0.0), c2 = c * c;  // (1 - v·h)^5 by products, not pow
        float fresnel = f0 + (1.0 - f0) * (c2 * c2 * c);
        direct += v_specular_f0.rgb * fresnel * (s + 8.0) / (8.0 * kPi) *
                  pow(max(dot(n, h), 0.0), s) * nl;
    } else if (t > 0.0) {
        direct = t * albedo * v_transmission.rgb / kPi * (-nl);
    }
    return ambient + u_sun_irradiance * sun_visibility(p) * direct;
}
)glsl";

// Outline test in the path tracer's quad coordinates (render/path/frame_scene.{h,cpp}): mask
// texel (floor(u·w), floor((1-v)·h)), or the analytic outline |x| <= 3.4 s(1-s)(1.2-0.4s).
constexpr const char* kLeafOutline = R"glsl(
uniform int u_has_mask;
uniform sampler2D u_mask;
bool leaf_inside(vec2 uv) {
    if (u_has_mask != 0) {
        ivec2 size = textureSize(u_mask, 0);
        ivec2 texel = clamp(ivec2(int(uv.x * float(size.x)), int((1.0 - uv.y) * float(size.y))),
                            ivec2(0), size - 1);
        return texelFetch(u_mask, texel, 0).r > 0.0;  // R8 texels are 0 or 1 (1/255 here)
    }
    float x = 2.0 * uv.x - 1.0, y = 2.0 * uv.y - 1.0;
    float s = 0.5 * (y + 1.0);
    return abs(x) <= 3.4 * s * (1.0 - s) * (1.2 - 0.4 * s);
}
)glsl";

// What each surface gives the fragment's main: position, unit normal (either side), albedo,
// material and view depth; leaves are cut out here.
constexpr const char* kMeshSurface = R"glsl(
in vec3 v_position;
in vec3 v_normal;
in float v_depth;
flat in vec3 v_albedo;
void surface(out vec3 p, out vec3 n, out vec3 albedo, out float depth) {
    p = v_position;
    n = normalize(v_normal);
    albedo = v_albedo;
    depth = v_depth;
}
)glsl";

// The outline test runs once per pixel (at the pixel centre's uv), so the inside of a quad is
// cut out per pixel while the quad's own edges get MSAA. Per-sample testing (`sample in`)
// antialiased the outline too but cost ~50 % more CPU per frame (docs/PERFORMANCE.md).
constexpr const char* kLeafSurface = R"glsl(
in vec3 v_position;
in vec2 v_uv;
in float v_depth;
flat in vec3 v_normal;
flat in vec3 v_albedo;
void surface(out vec3 p, out vec3 n, out vec3 albedo, out float depth) {
    if (!leaf_inside(v_uv)) discard;
    p = v_position;
    n = v_normal;
    albedo = v_albedo;
    depth = v_depth;
}
)glsl";

// The surface with its normal turned towards the camera; then one main per pass, for both
// surfaces: the lit colour (beauty) or the AOVs.
constexpr const char* kFacingSurface = R"glsl(
void facing_surface(out vec3 p, out vec3 n, out vec3 albedo, out float depth) {
    surface(p, n, albedo, depth);
    if (dot(n, u_camera_position - p) < 0.0) n = -n;
}
)glsl";

constexpr const char* kBeautyMain = R"glsl(
layout(location = 0) out vec4 o_beauty;
void main() {
    vec3 p, n, albedo;
    float depth;
    facing_surface(p, n, albedo, depth);
    o_beauty = vec4(shade(p, n, albedo), 1.0);
}
)glsl";

constexpr const char* kAovMain = R"glsl(
layout(location = 0) out vec4 o_normal_depth;
layout(location = 1) out vec4 o_albedo;
void main() {
    vec3 p, n, albedo;
    float depth;
    facing_surface(p, n, albedo, depth);
    o_normal_depth = vec4(n, depth);
    o_albedo = vec4(albedo, 1.0);
}
)glsl";

}  // namespace

std::string surface_vertex_shader(Surface surface) {
    if (surface == Surface::Mesh)
        return std::string(kVersion) + kMaterialTable + R"glsl(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in int a_material;
uniform mat4 u_world_to_clip;  // world_to_ndc, or the light's matrix in the shadow pass
uniform mat4 u_world_to_camera;
out vec3 v_position;
out vec3 v_normal;
out float v_depth;
flat out vec3 v_albedo;
void main() {
    v_position = a_position;
    v_normal = a_normal;
    v_albedo = u_albedo[a_material];
    pass_material(a_material);
    v_depth = -(u_world_to_camera * vec4(a_position, 1.0)).z;
    gl_Position = u_world_to_clip * vec4(a_position, 1.0);
}
)glsl";
    return std::string(kVersion) + kMaterialTable + R"glsl(
layout(location = 0) in vec3 i_corner0;
layout(location = 1) in vec3 i_edge_u;
layout(location = 2) in vec3 i_edge_v;
layout(location = 3) in vec3 i_albedo;
layout(location = 4) in int i_material;
uniform mat4 u_world_to_clip;
uniform mat4 u_world_to_camera;
uniform vec4 u_uv_box;  // the outline's uv bounds: (u0, v0, u1 - u0, v1 - v0)
out vec3 v_position;
out vec2 v_uv;
out float v_depth;
flat out vec3 v_normal;
flat out vec3 v_albedo;
void main() {  // triangle strip (0,0) (1,0) (0,1) (1,1) of the cropped uv box
    vec2 uv = u_uv_box.xy + vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * u_uv_box.zw;
    vec3 p = i_corner0 + uv.x * i_edge_u + uv.y * i_edge_v;
    v_position = p;
    v_uv = uv;
    v_normal = normalize(cross(i_edge_u, i_edge_v));  // towards the camera (ccw corners)
    v_albedo = i_albedo;
    pass_material(i_material);
    v_depth = -(u_world_to_camera * vec4(p, 1.0)).z;
    gl_Position = u_world_to_clip * vec4(p, 1.0);
}
)glsl";
}

std::string surface_fragment_shader(Surface surface, Pass pass) {
    std::string s = std::string(kVersion) + kLighting;
    if (surface == Surface::Leaf) s += kLeafOutline;
    s += surface == Surface::Mesh ? kMeshSurface : kLeafSurface;
    return s + kFacingSurface + (pass == Pass::Beauty ? kBeautyMain : kAovMain);
}

std::string shadow_fragment_shader(Surface surface) {
    if (surface == Surface::Mesh) return std::string(kVersion) + "void main() {}\n";
    return std::string(kVersion) + kLeafOutline + R"glsl(
in vec2 v_uv;
void main() {
    if (!leaf_inside(v_uv)) discard;
}
)glsl";
}

}  // namespace iamatree::render::raster
