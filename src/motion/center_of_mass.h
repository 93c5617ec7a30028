#pragma once
// Whole-body centre of mass from the de Leva (1996) segment table (docs/DESCRIPTORS.md spec §5.1),
// with the Dempster foot (ankle -> MTP, r = 0.5) because BVH has no heel.
#include <vector>

#include "motion/motion.h"

namespace iamatree::motion {

enum class BodyModel { DeLevaMale, DeLevaFemale };

// Whole-body CoM per frame from the segment table of docs/DESCRIPTORS.md spec §5 (de Leva, Dempster
// foot), using roles (pelvis/hips, neck, head, head_top (fallback head + 0.5*(head-neck)),
// shoulders, elbows, hands, hand tips, hips, knees, ankles, toes). Throws an input error naming the
// missing roles. Fallbacks: hand tip missing -> hand + 0.3 (hand - elbow) (wrist to 3rd metacarpale
// is about 0.3 forearm lengths); toe missing -> toe tip, else the foot mass sits at the ankle.
// Required: neck, head, both shoulders, elbows, hands, hips, knees, ankles.
// A frame where a needed point is NaN gives a NaN CoM.
std::vector<Vec3> center_of_mass(const Motion& m, BodyModel model = BodyModel::DeLevaMale);

// Per-point mass weights (segment mass assigned to the point that starts the segment), sum 1; 0 for
// points in no segment. Head+neck goes to the head joint (the head-top End Site is not a skeleton
// joint), trunk to the neck, upper arm to the shoulder, forearm to the elbow, hand to the hand,
// thigh to the hip, shank to the knee, foot to the ankle. Same required roles as center_of_mass().
std::vector<double> point_mass_weights(const Motion& m, BodyModel model = BodyModel::DeLevaMale);

}  // namespace iamatree::motion
