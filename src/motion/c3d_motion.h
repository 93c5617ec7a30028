#pragma once
// C3D files as a Motion (marker set -> roles and joint centres, gaps filled per policy).
#include <string>

#include "motion/load_motion.h"

namespace iamatree::motion {
Motion load_c3d_motion(const std::string& path, const LoadOptions& options);
}
