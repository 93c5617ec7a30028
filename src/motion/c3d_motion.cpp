// Placeholder until the C3D reader lands: C3D input is refused with a clear message.
#include "motion/c3d_motion.h"

#include "core/error.h"

namespace iamatree::motion {
Motion load_c3d_motion(const std::string& path, const LoadOptions&) {
    throw_input_error(path, 0, "C3D input is not supported by this build (expected a .bvh file)");
}
}  // namespace iamatree::motion
