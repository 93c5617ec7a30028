#pragma once
// Shared by `render` and `export`: the default scene and turning command-line options into
// scene overrides (so they are validated exactly like the scene file's own values).
#include <string>
#include <vector>

namespace iamatree::app {

// scenes/figure1.toml of the source tree the binary was built from, else of the current
// directory; throws an input error if neither exists.
std::string default_scene_path();

// A scene hash with the software version folded in (a new build may change pixels): the
// content hash written into frames and the animation hash written into caches.
std::string versioned_hash(const std::string& scene_hash);

// A TOML basic string literal: "a\"b".
std::string toml_quote(const std::string& s);

}  // namespace iamatree::app
