// Whole-body CoM and per-point mass weights (de Leva table, Dempster foot).
#include "motion/center_of_mass.h"

#include <gtest/gtest.h>

#include <numeric>

#include "bvh_test_util.h"
#include "core/error.h"
#include "motion/bvh_motion.h"

namespace iamatree::motion {
namespace {

Motion humanoid() { return bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), {}); }

TEST(CenterOfMass, WeightsSumToOneOnSegmentStarts) {
    const Motion m = humanoid();
    for (BodyModel model : {BodyModel::DeLevaMale, BodyModel::DeLevaFemale}) {
        const auto w = point_mass_weights(m, model);
        EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
        EXPECT_NEAR(w[m.role(Role::Neck)],
                    model == BodyModel::DeLevaMale ? 0.4346 : 0.4257 / 0.9999, 1e-9);
        EXPECT_EQ(w[m.role(Role::Pelvis)], 0.0);
    }
}

TEST(CenterOfMass, SymmetricPoseHasCentredCom) {
    const Motion m = humanoid();
    const auto com = center_of_mass(m);
    ASSERT_EQ(com.size(), 2u);
    EXPECT_NEAR(com[0].x, 0.0, 1e-9);  // left/right mirror
    // Hips at 0.95 m; the CoM of a standing body is near the hips (about 0.55 H).
    EXPECT_GT(com[0].z, 0.85);
    EXPECT_LT(com[0].z, 1.10);
    // Root drifts 0.5 cm in x at frame 1 and the left leg bends: CoM moves.
    EXPECT_GT(com[1].x, com[0].x);
}

TEST(CenterOfMass, MissingRolesAreNamed) {
    Motion m = humanoid();
    m.roles[static_cast<int>(Role::LeftElbow)] = -1;
    m.roles[static_cast<int>(Role::Neck)] = -1;
    try {
        center_of_mass(m);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("neck, left_elbow"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace iamatree::motion
