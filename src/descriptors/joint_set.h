#pragma once
// Which body points a descriptor aggregates, and their weights α_i (Σ α_i = 1),
// docs/DESCRIPTORS.md spec §0.3. Default: every skeleton joint (End Sites and finger joints
// excluded) with α_i = 1/N.
#include <string>
#include <vector>

#include "motion/motion.h"

namespace iamatree::descriptors {

struct JointSet {
    std::vector<int> index;     // point indices into the motion
    std::vector<double> alpha;  // same length, sums to 1
    int size() const { return static_cast<int>(index.size()); }
};

// True for points that are not skeleton joints: End Sites (roles head_top / *_tip, names with
// "End"/"Site"/"_end"/"_tip") and finger joints (names with finger/thumb/index/middle/ring/pinky).
bool is_end_site_or_finger(const motion::Motion& motion, int point);

// All skeleton joints of `motion`, uniform weights. Throws if there are none.
JointSet skeleton_joints(const motion::Motion& motion);

// The given points with uniform weights (points < 0 are skipped).
JointSet uniform_joints(const std::vector<int>& points);

// Replaces the weights of `set` by `weights[index]` renormalised to sum 1 (weights indexed by
// motion point). Throws if the weights of the set sum to zero.
void reweight(JointSet& set, const std::vector<double>& point_weights);

}  // namespace iamatree::descriptors
