#include "descriptors/analysis_limits.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace iamatree::descriptors {

void check_duration_limit(const motion::Motion& m, double rate_hz, double max_duration_s) {
    if (!(m.fps > 0.0)) return;  // the loaders refuse such files; nothing to estimate here
    const double duration_s = (m.frame_count - 1) / m.fps;
    if (!(duration_s > max_duration_s) && std::isfinite(duration_s)) return;
    std::ostringstream s;
    s.precision(6);
    s << "the motion lasts " << duration_s << " s (" << m.frame_count << " frames at " << m.fps
      << " fps, i.e. " << 1.0 / m.fps << " s per frame), "
      << static_cast<long long>(std::ceil(duration_s * rate_hz)) << " analysis frames at "
      << rate_hz << " Hz (expected at most " << max_duration_s
      << " s; check the file's frame time or rate, or raise the limit with --max-duration S)";
    throw_input_error(m.source, 0, s.str());
}

}  // namespace iamatree::descriptors
