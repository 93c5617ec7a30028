#include "motion/center_of_mass.h"

#include <string>

#include "core/error.h"

namespace iamatree::motion {
namespace {

// de Leva (1996) Table 4 (docs/DESCRIPTORS.md spec §5.1): mass fraction and CoM distance from the
// proximal end as a fraction of segment length; foot mass from de Leva with Dempster geometry.
struct SegmentParams {
    double mass, r;
};
struct BodyTable {
    SegmentParams head_neck, trunk, upper_arm, forearm, hand, thigh, shank, foot;
};
constexpr BodyTable kMale{{0.0694, 0.5002}, {0.4346, 0.5138}, {0.0271, 0.5772}, {0.0162, 0.4574},
                          {0.0061, 0.7900}, {0.1416, 0.4095}, {0.0433, 0.4395}, {0.0137, 0.50}};
constexpr BodyTable kFemale{{0.0668, 0.4841}, {0.4257, 0.4964}, {0.0255, 0.5754}, {0.0138, 0.4559},
                            {0.0056, 0.7474}, {0.1478, 0.3612}, {0.0481, 0.4352}, {0.0129, 0.50}};

const BodyTable& table(BodyModel model) {
    return model == BodyModel::DeLevaFemale ? kFemale : kMale;
}

void require_roles(const Motion& m) {
    static constexpr Role kRequired[] = {
        Role::Neck,       Role::Head,      Role::LeftShoulder, Role::RightShoulder, Role::LeftElbow,
        Role::RightElbow, Role::LeftHand,  Role::RightHand,    Role::LeftHip,       Role::RightHip,
        Role::LeftKnee,   Role::RightKnee, Role::LeftAnkle,    Role::RightAnkle};
    std::string missing;
    for (Role r : kRequired)
        if (!m.has(r)) missing += (missing.empty() ? "" : ", ") + std::string(role_name(r));
    if (!missing.empty())
        throw_input_error(m.source, 0,
                          "cannot compute the centre of mass: missing roles " + missing +
                              " (give them with a --roles override file)");
}

}  // namespace

std::vector<Vec3> center_of_mass(const Motion& m, BodyModel model) {
    require_roles(m);
    const BodyTable& t = table(model);
    const int neck = m.role(Role::Neck), head = m.role(Role::Head),
              head_top = m.role(Role::HeadTop);
    std::vector<Vec3> com(static_cast<std::size_t>(m.frame_count));
    // Segment CoM c = p_prox + r (p_dist - p_prox); CoM = sum m_s c_s / sum m_s (§1).
    auto seg = [](const Vec3& prox, const Vec3& dist, const SegmentParams& s) {
        return s.mass * (prox + s.r * (dist - prox));
    };
    const double total = t.head_neck.mass + t.trunk.mass +
                         2.0 * (t.upper_arm.mass + t.forearm.mass + t.hand.mass + t.thigh.mass +
                                t.shank.mass + t.foot.mass);
    struct Side {
        int shoulder, elbow, hand, hand_tip, hip, knee, ankle, toe, toe_tip;
    };
    const Side sides[2] = {
        {m.role(Role::LeftShoulder), m.role(Role::LeftElbow), m.role(Role::LeftHand),
         m.role(Role::LeftHandTip), m.role(Role::LeftHip), m.role(Role::LeftKnee),
         m.role(Role::LeftAnkle), m.role(Role::LeftToe), m.role(Role::LeftToeTip)},
        {m.role(Role::RightShoulder), m.role(Role::RightElbow), m.role(Role::RightHand),
         m.role(Role::RightHandTip), m.role(Role::RightHip), m.role(Role::RightKnee),
         m.role(Role::RightAnkle), m.role(Role::RightToe), m.role(Role::RightToeTip)}};
    for (int f = 0; f < m.frame_count; ++f) {
        const Vec3 x_neck = m.at(f, neck), x_head = m.at(f, head);
        // Vertex fallback (§5.1 PROPOSAL): head + half the neck length beyond the head joint.
        const Vec3 vertex = head_top >= 0 ? m.at(f, head_top) : x_head + 0.5 * (x_head - x_neck);
        const Vec3 mid_hip = 0.5 * (m.at(f, sides[0].hip) + m.at(f, sides[1].hip));
        Vec3 sum = seg(vertex, x_neck, t.head_neck) + seg(x_neck, mid_hip, t.trunk);
        for (const Side& s : sides) {
            const Vec3 sh = m.at(f, s.shoulder), el = m.at(f, s.elbow), ha = m.at(f, s.hand);
            const Vec3 tip = s.hand_tip >= 0 ? m.at(f, s.hand_tip) : ha + 0.3 * (ha - el);
            const Vec3 hi = m.at(f, s.hip), kn = m.at(f, s.knee), an = m.at(f, s.ankle);
            const Vec3 toe =
                s.toe >= 0 ? m.at(f, s.toe) : (s.toe_tip >= 0 ? m.at(f, s.toe_tip) : an);
            sum += seg(sh, el, t.upper_arm) + seg(el, ha, t.forearm) + seg(ha, tip, t.hand) +
                   seg(hi, kn, t.thigh) + seg(kn, an, t.shank) + seg(an, toe, t.foot);
        }
        com[f] = sum / total;
    }
    return com;
}

std::vector<double> point_mass_weights(const Motion& m, BodyModel model) {
    require_roles(m);
    const BodyTable& t = table(model);
    std::vector<double> w(static_cast<std::size_t>(m.point_count()), 0.0);
    auto add = [&](Role r, double mass) { w[m.role(r)] += mass; };
    add(Role::Head, t.head_neck.mass);
    add(Role::Neck, t.trunk.mass);
    add(Role::LeftShoulder, t.upper_arm.mass);
    add(Role::RightShoulder, t.upper_arm.mass);
    add(Role::LeftElbow, t.forearm.mass);
    add(Role::RightElbow, t.forearm.mass);
    add(Role::LeftHand, t.hand.mass);
    add(Role::RightHand, t.hand.mass);
    add(Role::LeftHip, t.thigh.mass);
    add(Role::RightHip, t.thigh.mass);
    add(Role::LeftKnee, t.shank.mass);
    add(Role::RightKnee, t.shank.mass);
    add(Role::LeftAnkle, t.foot.mass);
    add(Role::RightAnkle, t.foot.mass);
    double total = 0.0;
    for (double x : w) total += x;
    for (double& x : w) x /= total;  // de Leva female sums to 0.9999; renormalise to exactly 1
    return w;
}

}  // namespace iamatree::motion
