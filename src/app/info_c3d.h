#pragma once
// The C3D-specific part of `iamatree info` (processor, storage, analog, gaps, marker set, ...).
#include <nlohmann/json.hpp>
#include <string>

#include "motion/load_motion.h"

namespace iamatree::app {
nlohmann::json c3d_info(const std::string& path, const motion::LoadOptions& options);
}
