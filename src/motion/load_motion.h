#pragma once
// One entry point for every motion file: dispatches on the extension (.bvh, .c3d) and returns
// the motion in the project's frame (Z up, metres) at the file's own rate. Bad files throw
// iamatree::Error (input) with file[:line] or byte offset.
#include <optional>
#include <string>

#include "motion/motion.h"
#include "motion/units.h"

namespace iamatree::motion {

struct LoadOptions {
    std::optional<LengthUnit> units;  // none = from the file or inferred from stature
    std::optional<UpAxis> up_axis;    // none = the format's convention (BVH y, C3D z)
    std::string roles_file;           // BVH: TOML override of joint -> role for unusual skeletons
    std::string markerset;    // C3D: marker-set name or TOML file; "" = choose by label match
    double gap_fill_s = 0.1;  // C3D: fill gaps up to this long by cubic interpolation
};

Motion load_motion(const std::string& path, const LoadOptions& options = {});

}  // namespace iamatree::motion
