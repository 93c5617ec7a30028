#include "descriptors/descriptor_labels.h"

#include "core/error.h"

namespace iamatree::descriptors {

namespace {
// Units: docs/DESCRIPTORS.md "The descriptors" (the formulas' own units, positions in metres).
constexpr DescriptorLabel kLabels[] = {
    {"com_x", "CoM x", "m"},
    {"com_y", "CoM y", "m"},
    {"com_z", "CoM z", "m"},
    {"com_offset_x", "CoM offset x", "m"},
    {"com_offset_y", "CoM offset y", "m"},
    {"com_offset_z", "CoM offset z", "m"},
    {"bounding_volume", "Bounding Volume", "m³"},
    {"shape_directional", "Shape Directional", "1/m"},
    {"flow_effort", "Flow Effort", "m/s³"},
    {"time_effort", "Time Effort", "m/s²"},
    {"time_effort_1", "Time Effort (1 frame)", "m/s²"},
    {"space_effort", "Space Effort", "1"},
    {"weight_effort", "Weight Effort", "m²/s²"},
    {"extensiveness", "Extensiveness", "m"},
};
}  // namespace

std::span<const DescriptorLabel> descriptor_labels() { return kLabels; }

const DescriptorLabel& descriptor_label(const std::string& column) {
    for (const DescriptorLabel& l : kLabels)
        if (l.column == column) return l;
    throw_internal_error("descriptor column '" + column + "' has no label (descriptor_labels.cpp)");
}

std::string descriptor_axis_label(const std::string& column) {
    const DescriptorLabel& l = descriptor_label(column);
    return std::string(l.title) + " [" + std::string(l.unit) + "]";
}

}  // namespace iamatree::descriptors
