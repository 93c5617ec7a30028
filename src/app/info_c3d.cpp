// Placeholder until the C3D reader lands.
#include "app/info_c3d.h"

#include "motion/c3d_motion.h"

namespace iamatree::app {
nlohmann::json c3d_info(const std::string& path, const motion::LoadOptions& options) {
    motion::load_c3d_motion(path, options);  // throws: not supported yet
    return {};
}
}  // namespace iamatree::app
