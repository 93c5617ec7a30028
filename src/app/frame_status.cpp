#include "app/frame_status.h"

#include "image/image_check.h"

namespace iamatree::app {

FrameStatus frame_status(const FrameOutputs& outputs, const std::string& expected_hash) {
    for (const std::string& file : {outputs.exr, outputs.png}) {
        if (file.empty()) continue;
        const image::ImageCheck c = image::check_image_file(file);
        if (c.state == image::FileState::Missing) return {FrameState::Missing, file, "missing"};
        if (c.state == image::FileState::Torn) return {FrameState::Torn, file, c.problem};
        const std::string hash = c.header.attribute("contentHash");
        if (!expected_hash.empty() && hash != expected_hash)
            return {FrameState::Stale, file,
                    "made from other inputs (contentHash " + (hash.empty() ? "none" : hash) +
                        ", expected " + expected_hash + ")"};
    }
    return {FrameState::Current, "", ""};
}

}  // namespace iamatree::app
