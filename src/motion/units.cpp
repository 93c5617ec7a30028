#include "motion/units.h"

#include <cmath>

#include "core/error.h"

namespace iamatree::motion {
namespace {
struct UnitEntry {
    const char* name;
    double metres;
};
// "cmu": the CMU mocap ASF/BVH conversions measure in inches / 0.45 (1 unit = 5.644 cm; a
// standing subject is about 30 units tall).
constexpr UnitEntry kUnits[] = {
    {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"cmu", 0.0254 / 0.45}};
}  // namespace

double metres_per_unit(const std::string& unit, const std::string& context) {
    for (const auto& u : kUnits)
        if (unit == u.name) return u.metres;
    throw_input_error(context, 0,
                      "unknown length unit '" + unit + "' (expected m, cm, mm, in or cmu)");
}

std::string infer_units_from_stature(double raw) {
    if (!(raw > 0.0) || !std::isfinite(raw)) return "cm";
    const char* best = "cm";
    double best_d = 1e300;
    for (const auto& u : kUnits) {
        const double d = std::abs(std::log(raw * u.metres / 1.7));
        if (d < best_d) {
            best_d = d;
            best = u.name;
        }
    }
    return best;
}

AxisMap axis_map(const std::string& up_axis, const std::string& context) {
    if (up_axis == "y" || up_axis == "Y") return AxisMap{'y'};
    if (up_axis == "z" || up_axis == "Z") return AxisMap{'z'};
    if (up_axis == "x" || up_axis == "X") return AxisMap{'x'};
    throw_input_error(context, 0, "unknown up axis '" + up_axis + "' (expected x, y or z)");
}

}  // namespace iamatree::motion
