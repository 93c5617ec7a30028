#pragma once
// How a descriptor column is named for people: its title and SI unit, one row per column of
// descriptor_names(), in that order. Figures (plot.cpp) and the docs (docs/DESCRIPTORS.md "The
// descriptors", checked by tests/descriptors) read the units from this one table.
#include <span>
#include <string>
#include <string_view>

namespace iamatree::descriptors {

struct DescriptorLabel {
    std::string_view column;  // as in descriptor_names()
    std::string_view title;   // "CoM offset y", "Weight Effort"
    std::string_view unit;    // SI, in Unicode ("m³", "m/s²"); "1" for a ratio
};

std::span<const DescriptorLabel> descriptor_labels();

// The row of `column`; throws an internal error for a column without one (a new descriptor
// must add its row: tests/descriptors checks every name has one).
const DescriptorLabel& descriptor_label(const std::string& column);

// "Weight Effort [m²/s²]"; a ratio gets "Space Effort [1]".
std::string descriptor_axis_label(const std::string& column);

}  // namespace iamatree::descriptors
