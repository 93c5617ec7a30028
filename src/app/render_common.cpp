#include "app/render_common.h"

#include <filesystem>

#include "app/version.h"
#include "core/error.h"
#include "core/hash.h"

#ifndef IAT_SOURCE_ROOT
#define IAT_SOURCE_ROOT "."
#endif

namespace fs = std::filesystem;

namespace iamatree::app {

std::string default_scene_path() {
    const fs::path built = fs::path(IAT_SOURCE_ROOT) / "scenes" / "figure1.toml";
    const fs::path local = fs::path("scenes") / "figure1.toml";
    std::error_code ec;
    if (fs::is_regular_file(built, ec)) return built.string();
    if (fs::is_regular_file(local, ec)) return local.string();
    throw_input_error("", 0,
                      "no SCENE given and the default scene was not found (looked for " +
                          built.string() + " and ./" + local.string() + "); pass a scene file");
}

std::string versioned_hash(const std::string& scene_hash) {
    return hex16(fnv1a(std::string("iamatree ") + kVersion, fnv1a(scene_hash)));
}

std::string toml_quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

}  // namespace iamatree::app
