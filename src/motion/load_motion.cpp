// Dispatch by file extension (case-insensitive): .bvh -> BVH reader, .c3d -> C3D reader.
#include "motion/load_motion.h"

#include <filesystem>

#include "core/error.h"
#include "core/input_file.h"
#include "motion/bvh_motion.h"
#include "motion/c3d_motion.h"

namespace iamatree::motion {

Motion load_motion(const std::string& path, const LoadOptions& options) {
    require_regular_file(path);  // before the extension: a directory is not an unknown format
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (ext == ".bvh") return load_bvh_motion(path, options);
    if (ext == ".c3d") return load_c3d_motion(path, options);
    throw_input_error(path, 0, "unknown motion format (expected .bvh or .c3d)");
}

}  // namespace iamatree::motion
