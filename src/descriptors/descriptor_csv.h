#pragma once
// `<stem>.descriptors.csv`: header "frame,time_s,<descriptor_names()>" and, with a calibration,
// the normalised columns "n_<name>" (clamp((x − lo)/(hi − lo), 0, 1)). One row per analysis
// frame; SI units; numbers in the shortest form that reads back exactly; a gap is "nan".
#include <string>

#include "descriptors/descriptor_table.h"

namespace iamatree::descriptors {

std::string csv_header(bool normalised);
// calibration may be null. Writes atomically.
void write_descriptor_csv(const DescriptorTable& t, const Calibration* calibration,
                          const std::string& path);
// Reads a CSV written by write_descriptor_csv (raw columns only; n_* are ignored). Errors name
// file and line.
DescriptorTable read_descriptor_csv(const std::string& path, double rate_hz = 200.0);

}  // namespace iamatree::descriptors
