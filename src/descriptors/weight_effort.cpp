#include "descriptors/weight_effort.h"

namespace iamatree::descriptors {

void weight_effort(const Kinematics& kin, const JointSet& joints, int T, WindowAlign align,
                   std::vector<double>& per_frame, std::vector<double>& out) {
    per_frame.resize(static_cast<std::size_t>(kin.frames));
    for (int k = 0; k < kin.frames; ++k) {
        double e = 0.0;  // E(k) = Σ_i α_i ‖v_i(k)‖²
        for (int q = 0; q < joints.size(); ++q) {
            const Vec3& v = kin.vel(k, joints.index[q]);
            e += joints.alpha[q] * glm::dot(v, v);
        }
        per_frame[static_cast<std::size_t>(k)] = e;
    }
    windowed_max(per_frame, T, align, kin.va_min(), kin.va_max(), out);
}

}  // namespace iamatree::descriptors
