#pragma once
// How the scene camera changes from frame to frame (docs/SCENES.md "Camera moves, framing and
// shots"), as pure data: keyframes ([[camera.key]], interpolated by camera_keys.h), or framing
// (camera.frame), which places the camera from the bounds of what it frames (pipeline/
// camera_framing.h, since only pipeline/ sees the animation); and which named shot
// ([camera.shots.NAME], read by camera_section.h) camera.shot / `--camera NAME` chose. The
// renderers never see this: they get one finished Camera per frame (FrameGeometry::camera).
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree::scene {

// One [[camera.key]]: where the camera is at `time_s` (seconds on the animation's time base:
// output frame f is at f / render.fps). fov_deg, focus_distance and aperture_radius are animated
// only if every key gives them (CameraKeys); otherwise the camera's own value holds.
struct CameraKey {
    double time_s = 0.0;
    Vec3 position{0.0}, look_at{0.0};
    double fov_deg = 40.0, focus_distance = 0.0, aperture_radius = 0.0;
    int line = 0;  // line of the key's table, for messages
};

struct CameraKeys {
    std::vector<CameraKey> keys;  // strictly increasing time_s; empty = not keyed
    bool fov = false, focus = false, aperture = false;  // which optional fields are animated
};

// What camera.frame frames: "trees", "tree:NAME", "performer", "performer:NAME", "all".
enum class FrameTarget { None, Trees, Tree, Performers, Performer, All };
// Whether framing fits the bounds over the whole animation (one still camera) or at each frame.
enum class FrameOver { Animation, Frame };
inline constexpr EnumName<FrameOver> kFrameOverNames[] = {{FrameOver::Animation, "animation"},
                                                          {FrameOver::Frame, "frame"}};
constexpr std::span<const EnumName<FrameOver>> enum_names(FrameOver) { return kFrameOverNames; }

struct CameraFraming {
    FrameTarget target = FrameTarget::None;
    int index = -1;        // Tree / Performer: index into Scene::trees / Scene::performers
    double margin = 0.05;  // fraction of the film's width and height kept free on each side
    FrameOver over = FrameOver::Animation;
    // The view direction is look_at - position when either is given, else the default view
    // (kDefaultFramingAzimuthDeg / kDefaultFramingElevationDeg).
    bool has_direction = false;
    bool enabled() const { return target != FrameTarget::None; }
};

// The default framing view: the camera looks at the scene from the front right, its view
// direction turned this far from +Y towards -X (so it stands at -Y, +X) and this far downwards.
inline constexpr double kDefaultFramingAzimuthDeg = 30.0;
inline constexpr double kDefaultFramingElevationDeg = 20.0;

struct CameraMove {
    std::string shot;                // the chosen [camera.shots.NAME]; "" = [camera] itself
    std::vector<std::string> shots;  // every shot's name, in file order
    CameraKeys keys;
    CameraFraming framing;
    bool moves() const { return !keys.keys.empty() || framing.enabled(); }
};

}  // namespace iamatree::scene
