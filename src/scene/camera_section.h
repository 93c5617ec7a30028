#pragma once
// Reading the [camera] section with its keys, framing and named shots (docs/SCENES.md).
#include "core/toml_reader.h"
#include "scene/scene.h"

namespace iamatree::scene {

// The [camera] section: the camera it (or the chosen shot) describes and how it moves. Shots are
// all read and checked, chosen or not; a shot is a whole camera read like [camera] (same keys and
// built-in defaults, nothing inherited). An unknown camera.shot is an input error naming `scene`
// (no line: it usually comes from --camera). `scene` already holds the trees and performers that
// camera.frame may name. With keys, `camera` is the camera at time 0.
struct CameraSection {
    Camera camera;
    CameraMove move;
};
CameraSection parse_camera_section(const TomlTable& table, const Scene& scene);

}  // namespace iamatree::scene
