#pragma once
// C3D files as a Motion (marker set -> roles and joint centres, gaps filled per policy).
#include <string>
#include <vector>

#include "motion/c3d_reader.h"
#include "motion/gap_fill.h"
#include "motion/load_motion.h"

namespace iamatree::motion {

// What the conversion did, for `info` and tests.
struct C3dLoadReport {
    std::string markerset;            // chosen set's name, "" if none
    std::string markerset_source;     // "builtin" or the file
    bool markerset_complete = false;  // supplies every required role
    std::vector<Role> missing_roles;  // required roles the set (or nothing) does not supply
    struct RoleMarkers {
        Role role;
        std::vector<std::string> markers;  // labels combined into the role's point
    };
    std::vector<RoleMarkers> roles;
    std::vector<GapStats> gaps;  // per point of the Motion, after filling
    int max_gap_frames = 0;      // fill limit used
    int filled_samples = 0;
    double metres_per_unit = 0.001;
};

Motion load_c3d_motion(const std::string& path, const LoadOptions& options);

// The conversion behind load_c3d_motion, on an already parsed file (also used by the fuzzer):
// units -> metres, optional up-axis change, gap filling, marker-set roles as virtual points.
Motion c3d_to_motion(const C3dFile& file, const LoadOptions& options,
                     C3dLoadReport* report = nullptr);

}  // namespace iamatree::motion
