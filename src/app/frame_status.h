#pragma once
// Is a frame done? Every file it writes (the EXR, if any, and the PNG) present, whole (decoded
// in full, pixelHash verified: image/image_check.h) and made from the expected inputs (its
// contentHash). Shared by render --skip-existing and `iamatree check`.
#include <string>

#include "app/render_plan.h"

namespace iamatree::app {

enum class FrameState { Current, Missing, Torn, Stale };

struct FrameStatus {
    FrameState state = FrameState::Missing;
    std::string file;     // the first file that is not current
    std::string problem;  // why
};

// `expected_hash` "" = do not check staleness (check without --scene).
FrameStatus frame_status(const FrameOutputs& outputs, const std::string& expected_hash);

}  // namespace iamatree::app
