#pragma once
// The rendering half of a scene file (camera, sun, sky, ground, materials, render settings,
// output pattern) plus its trees, as pure data. Loaded and validated by load_scene
// (scene/scene_file.cpp); every path is absolute after loading. Units: metres, degrees,
// W/m² (linear Rec.709 per channel). World: right-handed, Z up.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/math.h"
#include "image/filter.h"
#include "image/view_transform.h"
#include "scene/calibration_set.h"
#include "scene/camera_move.h"
#include "scene/performer_spec.h"
#include "scene/tree_spec.h"

namespace iamatree::scene {

// How the shutter weights time within its interval (docs/RENDERING.md "Motion blur"): box = all
// instants equally (an ideal shutter), triangle = rising to the frame time and falling again
// (density 4 min(u, 1 - u) over the interval: softer trails, half the blur's visual length).
enum class ShutterCurve { Box, Triangle };
inline constexpr EnumName<ShutterCurve> kShutterCurveNames[] = {
    {ShutterCurve::Box, "box"}, {ShutterCurve::Triangle, "triangle"}};
constexpr std::span<const EnumName<ShutterCurve>> enum_names(ShutterCurve) {
    return kShutterCurveNames;
}

// Pinhole or thin-lens camera. `up` need not be orthogonal to the view direction.
struct Camera {
    Vec3 position{0.0, -6.0, 1.2};
    Vec3 look_at{0.0, 0.0, 1.0};
    Vec3 up{0.0, 0.0, 1.0};
    double fov_deg = 40.0;         // vertical field of view
    double aperture_radius = 0.0;  // thin lens radius [m]; 0 = pinhole
    double focus_distance = 0.0;   // [m]; 0 = distance from position to look_at
    // Motion blur: the shutter is open for `shutter` of a frame (0.5 = a 180° shutter), centred
    // on the frame's time (Blender's default); 0 = sharp frames.
    double shutter = 0.5;
    ShutterCurve shutter_curve = ShutterCurve::Box;
};

// A distant disc light.
struct Sun {
    bool enabled = true;
    Vec3 direction{0.0, 0.0, 1.0};  // from the scene towards the sun, normalised
    double angular_diameter_deg = 0.53;
    Vec3 irradiance{3.0, 3.0, 3.0};  // on a plane facing the sun, per channel [W/m²]
};

// What the sky is: "none" is read as a black constant sky (only the sun lights the scene).
enum class SkyType { Gradient, Constant, Environment, None };
inline constexpr EnumName<SkyType> kSkyTypeNames[] = {{SkyType::Gradient, "gradient"},
                                                      {SkyType::Constant, "constant"},
                                                      {SkyType::Environment, "environment"},
                                                      {SkyType::None, "none"}};
constexpr std::span<const EnumName<SkyType>> enum_names(SkyType) { return kSkyTypeNames; }

// Radiance arriving from infinitely far away (every direction the sun disc does not cover).
struct Sky {
    SkyType type = SkyType::Gradient;  // never None after loading (see SkyType)
    // gradient: radiance blends horizon -> zenith with the elevation (sin of it) above the
    // horizon; every direction below the horizon sees `ground`.
    Vec3 zenith{0.25, 0.45, 0.9};
    Vec3 horizon{0.8, 0.9, 1.0};
    Vec3 ground{0.3, 0.28, 0.25};
    Vec3 constant{1.0, 1.0, 1.0};  // constant: the same radiance everywhere
    std::string environment;       // environment: equirectangular EXR (absolute path)
    double intensity = 1.0;        // multiplies every type
    double rotation_deg = 0.0;     // environment: rotation about +Z
};

// A square ground plane z = height, centred under the origin.
struct Ground {
    bool enabled = true;
    double height = 0.0;
    double size = 50.0;               // half-extent [m]
    std::string material = "ground";  // name in Scene::materials
};

// A subset of OpenPBR (names as in the OpenPBR spec / Arnold / MaterialX), enough for bark,
// leaves and ground. Leaves use the per-leaf albedo of LeafGeometry in place of base_color.
struct Material {
    std::string name;
    std::string file;  // where it was loaded from ("<embedded>/x.toml" if built in)
    double base_weight = 1.0;
    Vec3 base_color{0.8, 0.8, 0.8};  // linear Rec.709 reflectance
    double base_metalness = 0.0;
    double base_diffuse_roughness = 0.0;
    double specular_weight = 0.0;  // GGX specular layer (dielectric) over the base
    Vec3 specular_color{1.0, 1.0, 1.0};
    double specular_roughness = 0.5;
    double specular_ior = 1.5;
    double transmission_weight = 0.0;        // with geometry_thin_walled: diffuse transmission
    Vec3 transmission_color{1.0, 1.0, 1.0};  // multiplies the transmitted part (tint)
    double subsurface_weight = 0.0;
    Vec3 subsurface_color{0.8, 0.8, 0.8};
    double subsurface_radius = 1.0;
    bool geometry_thin_walled = false;  // a two-sided sheet (leaves), no interior
    double geometry_opacity = 1.0;      // uniform opacity, times the mask
    std::string opacity_mask;  // leaf-shape alpha mask image (absolute); "" = analytic leaf
};

// Which renderer draws a frame: the Embree path tracer or the OpenGL raster (the paper's look).
enum class RendererKind { Path, Raster };
inline constexpr EnumName<RendererKind> kRendererKindNames[] = {{RendererKind::Path, "path"},
                                                                {RendererKind::Raster, "raster"}};
constexpr std::span<const EnumName<RendererKind>> enum_names(RendererKind) {
    return kRendererKindNames;
}
// The raster renderer's GL: EGL surfaceless (default) or OSMesa; llvmpipe pinned or any device.
enum class GlBackend { Egl, OsMesa };
inline constexpr EnumName<GlBackend> kGlBackendNames[] = {{GlBackend::Egl, "egl"},
                                                          {GlBackend::OsMesa, "osmesa"}};
constexpr std::span<const EnumName<GlBackend>> enum_names(GlBackend) { return kGlBackendNames; }
enum class GlDevice { Llvmpipe, Any };
inline constexpr EnumName<GlDevice> kGlDeviceNames[] = {{GlDevice::Llvmpipe, "llvmpipe"},
                                                        {GlDevice::Any, "any"}};
constexpr std::span<const EnumName<GlDevice>> enum_names(GlDevice) { return kGlDeviceNames; }
// What a frame shows: every subject, the trees alone, or the [[performer]] stick figures alone
// (the paper's "Character" condition: `compare --conditions character,…`, the study kit).
enum class Subjects { All, Trees, Performers };
inline constexpr EnumName<Subjects> kSubjectsNames[] = {
    {Subjects::All, "all"}, {Subjects::Trees, "trees"}, {Subjects::Performers, "performers"}};
constexpr std::span<const EnumName<Subjects>> enum_names(Subjects) { return kSubjectsNames; }

// What the camera sees of the sky and the ground (docs/RENDERING.md, "Transparent film"):
// opaque = everything; transparent = alpha from primary visibility, the sky and the ground
// invisible to the camera (still lighting the scene, in reflections and shadows), the ground a
// shadow catcher (black, alpha = how much of its light the scene's objects block).
enum class FilmMode { Opaque, Transparent };
inline constexpr EnumName<FilmMode> kFilmModeNames[] = {{FilmMode::Opaque, "opaque"},
                                                        {FilmMode::Transparent, "transparent"}};
constexpr std::span<const EnumName<FilmMode>> enum_names(FilmMode) { return kFilmModeNames; }

// A crop window as fractions of the image (pbrt's --cropwindow): x0 < x1, y0 < y1 in [0, 1],
// y from the top. The whole image by default.
struct CropWindow {
    double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
    bool whole() const { return x0 == 0.0 && x1 == 1.0 && y0 == 0.0 && y1 == 1.0; }
};
// The pixels a crop window covers in a width × height image: [x0, x1) × [y0, y1), each edge at
// ceil(fraction · size) as pbrt does, never empty.
struct PixelWindow {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
};
PixelWindow crop_pixels(const CropWindow& crop, int width, int height);

struct RenderSettings {
    int width = 1280, height = 720;
    int spp = 64;       // samples per pixel
    int max_depth = 8;  // path vertices after the camera
    // Adaptive sampling (docs/RENDERING.md): a pixel stops when its mean luminance's standard
    // error <= noise_threshold × sqrt(mean), after min_spp samples or more (0 = auto: 16, capped
    // at spp; rounded up to a multiple of 8); spp is then the maximum. 0 = off: every pixel
    // takes spp samples.
    double noise_threshold = 0.0;
    int min_spp = 0;
    image::FilterKind filter = image::FilterKind::BlackmanHarris;
    double filter_radius_px = 1.5;
    std::uint64_t seed = 0;
    bool lock_seed = false;    // same noise pattern every frame
    int threads = 0;           // 0 = all available
    double exposure_ev = 0.0;  // applied in the PNG view transform only
    image::ViewKind view = image::ViewKind::AcesNarkowicz;  // PNG/TIFF view transform
    // render.view = "ocio:VIEW": this OpenColorIO view replaces `view` (image/ocio_view.h), from
    // render.ocio_config (absolute; "" = the OCIO environment variable).
    std::string ocio_view, ocio_config;
    FilmMode film = FilmMode::Opaque;
    int bit_depth = 8;   // of the PNG/TIFF: 8 or 16 bits per channel
    double dpi = 0.0;    // resolution metadata of every image file; 0 = none
    CropWindow crop;     // render only this part of the image (a smaller image)
    std::string frames;  // RANGE (scene/frame_range.h); "" = the scene's default frame
    double fps = 25.0;   // output frame rate
    // Which renderer draws the frames (docs/RENDERING.md); the raster renderer's GL backend,
    // device pin, MSAA samples and sun shadow-map size (0 = no shadows).
    RendererKind renderer = RendererKind::Path;
    GlBackend gl_backend = GlBackend::Egl;
    GlDevice gl_device = GlDevice::Llvmpipe;
    int msaa = 4;
    int shadow_map = 2048;
    Subjects subjects = Subjects::All;
};

// The display transform of the PNG/TIFF: render.view with render.exposure_ev; "ocio:VIEW" loads
// the OpenColorIO config (an input error when it or the view is missing, listing the views).
image::ViewTransform view_transform(const RenderSettings& r);

struct Scene {
    std::string file;            // absolute path of the scene file
    std::string dir;             // its directory
    std::string hash;            // content hash (scene_file.h content_hash), 16 hex digits
    std::string animation_hash;  // what the simulation depends on (scene_file.h)
    std::vector<TreeSpec> trees;
    std::vector<PerformerSpec> performers;             // stick figures (the paper's "Character")
    std::vector<CalibrationSetSpec> calibration_sets;  // named by `calibration = "set:NAME"`
    Camera camera;           // the still camera; with camera keys, the camera at time 0
    CameraMove camera_move;  // keys / framing / chosen shot (scene/camera_move.h)
    Sun sun;
    Sky sky;
    Ground ground;
    std::vector<Material> materials;  // every material the scene names, loaded once
    RenderSettings render;
    std::string output;  // output pattern (scene/output_pattern.h), absolute

    // Index into `materials`, or -1 if there is no material of that name.
    int material_index(const std::string& name) const;
};

// Loads and validates a scene file. `defines` are "-D key=value" overrides applied to the TOML
// before validation: dotted keys ("render.spp=16", "camera.fov_deg=30", "tree[0].seed=3"),
// values in TOML syntax (a bare word is taken as a string). Unknown keys, wrong types and
// out-of-range values are input errors with file:line.
Scene load_scene(const std::string& path, const std::vector<std::string>& defines = {});

}  // namespace iamatree::scene
