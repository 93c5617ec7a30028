#pragma once
// Raw C3D file -> C3dFile: header, parameter section, 3-D point samples (as stored, in the
// file's units) and analog layout. Analog samples are skipped (their size is accounted for).
// Everything is validated against the file length before anything is allocated; bad input
// throws an input error naming the byte offset and the field.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "motion/c3d_parameters.h"

namespace iamatree::motion {

struct C3dFile {
    std::string name;  // file name for messages
    C3dProcessor processor = C3dProcessor::Intel;
    bool float_storage = false;  // POINT:SCALE < 0
    double point_scale = 1.0;    // |scale| (int16 units -> file units; residual scale)
    double rate_hz = 0.0;        // POINT:RATE (or header)
    int point_count = 0;         // points per frame (POINT:USED)
    int first_frame = 1;         // 1-based frame number of the first sample
    int frame_count = 0;
    std::string units;                     // POINT:UNITS as stored ("mm", "m", ...), "" if absent
    std::vector<std::string> labels;       // point_count unique labels
    std::vector<std::string> label_notes;  // what was changed to make them unique / non-empty
    std::string x_screen, y_screen;        // POINT:X_SCREEN / Y_SCREEN ("" if absent)

    int analog_channels = 0;
    double analog_rate_hz = 0.0;
    int analog_samples_per_frame = 0;  // per channel
    int analog_values_per_frame = 0;   // as laid out in each frame

    std::int64_t data_start = 0;  // byte offset of the first frame
    std::int64_t frame_bytes = 0;
    std::int64_t trailing_bytes = 0;            // after the last frame (block padding)
    std::vector<std::string> notes;             // tolerated inconsistencies, for `info`
    std::vector<std::string> header_conflicts;  // header vs parameters (c3d_header_check.h)

    // Frame-major [frame * point_count + point]: x, y, z in file units; NaN when invalid
    // (residual word negative, or all three coordinates exactly 0).
    std::vector<float> xyz;
    // The 4th word as stored (int16 value, or the float value for float storage).
    std::vector<float> fourth;

    C3dParameterSection parameters;

    float x(int frame, int point) const {
        return xyz[3 * (static_cast<std::size_t>(frame) * point_count + point)];
    }
    bool valid(int frame, int point) const { return !std::isnan(x(frame, point)); }
};

// Parses a whole file held in memory (the fuzzer's entry point).
C3dFile parse_c3d(std::string_view bytes, std::string name);
// Reads and parses a file.
C3dFile read_c3d(const std::string& path);

}  // namespace iamatree::motion
