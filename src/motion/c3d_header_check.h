#pragma once
// C3D header words that contradict the parameter section. The reader takes the parameters
// (POINT:USED, POINT:RATE, POINT:SCALE, POINT:FRAMES) and falls back on the header only where
// the parameters do not fit; a file whose two descriptions disagree is suspect either way, so
// each disagreement is reported, naming both values, and `load_c3d_motion` warns with it.
#include <string>
#include <vector>

#include "motion/c3d_parameters.h"

namespace iamatree::motion {

// The header words the check compares (word numbers of the C3D header, 1-based).
struct C3dHeaderWords {
    int points = 0;        // word 2
    int first_frame = 0;   // word 4
    int last_frame = 0;    // word 5 (65535: "see the parameters", no contradiction)
    float scale = 0.0f;    // words 7-8
    float rate_hz = 0.0f;  // words 11-12
};

// One message per contradiction, e.g. "header point count 12 contradicts POINT:USED 10".
std::vector<std::string> c3d_header_conflicts(const C3dHeaderWords& header,
                                              const C3dParameterSection& parameters);

}  // namespace iamatree::motion
