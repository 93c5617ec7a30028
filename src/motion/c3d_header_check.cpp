#include "motion/c3d_header_check.h"

#include <cmath>
#include <cstdio>

namespace iamatree::motion {
namespace {

// Nine significant digits: a float32 header word prints in full (0.100000001).
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// The first value of GROUP:NAME when it is present and finite.
bool first_value(const C3dParameterSection& ps, const char* group, const char* name, bool unsign,
                 double& out) {
    const C3dParameter* p = ps.find(group, name);
    if (!p || p->count() == 0 || p->type == -1) return false;
    out = p->number(0, unsign);
    return std::isfinite(out);
}

bool differ(double a, double b) { return std::abs(a - b) > 1e-6 * std::max(std::abs(a), 1.0); }

}  // namespace

std::vector<std::string> c3d_header_conflicts(const C3dHeaderWords& h,
                                              const C3dParameterSection& ps) {
    std::vector<std::string> out;
    double v = 0.0;
    if (first_value(ps, "POINT", "USED", true, v) && static_cast<int>(v) != h.points)
        out.push_back("header point count " + std::to_string(h.points) +
                      " contradicts POINT:USED " + num(v));
    if (first_value(ps, "POINT", "RATE", false, v) && v > 0.0 && std::isfinite(h.rate_hz) &&
        h.rate_hz > 0.0f && differ(v, h.rate_hz))
        out.push_back("header frame rate " + num(h.rate_hz) + " Hz contradicts POINT:RATE " +
                      num(v) + " Hz");
    if (first_value(ps, "POINT", "SCALE", false, v) && std::isfinite(h.scale) && differ(v, h.scale))
        out.push_back("header scale " + num(h.scale) + " contradicts POINT:SCALE " + num(v));
    // Frame range: only when the header's is complete (65535 defers to the parameters) and
    // POINT:FRAMES holds a count that fits 16 bits (beyond, the header cannot say it).
    if (h.last_frame != 65535 && h.last_frame >= h.first_frame &&
        first_value(ps, "POINT", "FRAMES", true, v) && v > 0.0 && v <= 65535.0) {
        const int frames = h.last_frame - h.first_frame + 1;
        if (static_cast<int>(v) != frames)
            out.push_back("header frame range " + std::to_string(h.first_frame) + "-" +
                          std::to_string(h.last_frame) + " (" + std::to_string(frames) +
                          " frames) contradicts POINT:FRAMES " + num(v));
    }
    return out;
}

}  // namespace iamatree::motion
