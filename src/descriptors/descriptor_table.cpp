#include "descriptors/descriptor_table.h"

#include <algorithm>

#include "core/error.h"

namespace iamatree::descriptors {

const std::vector<double>& DescriptorTable::column(const std::string& name) const {
    auto it = columns.find(name);
    if (it == columns.end()) throw_input_error("", 0, "unknown descriptor '" + name + "'");
    return it->second;
}

double Calibration::normalise(const std::string& name, double x) const {
    auto it = ranges.find(name);
    if (it == ranges.end())
        throw_input_error("", 0, "calibration has no range for descriptor '" + name + "'");
    const Range& r = it->second;
    if (!(r.hi > r.lo)) return 0.5;
    return std::clamp((x - r.lo) / (r.hi - r.lo), 0.0, 1.0);
}

}  // namespace iamatree::descriptors
