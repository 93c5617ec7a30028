#include "descriptors/flow_effort.h"

namespace iamatree::descriptors {

void flow_effort(const Kinematics& kin, const JointSet& joints, int T, WindowAlign align,
                 std::vector<double>& per_frame, WindowScratch& scratch, std::vector<double>& out) {
    per_frame.resize(static_cast<std::size_t>(kin.frames));
    for (int k = 0; k < kin.frames; ++k) {
        double s = 0.0;  // Σ_i α_i ‖j_i(k)‖
        for (int q = 0; q < joints.size(); ++q)
            s += joints.alpha[q] * glm::length(kin.jerk(k, joints.index[q]));
        per_frame[static_cast<std::size_t>(k)] = s;
    }
    windowed_mean(per_frame, T, align, kin.j_min(), kin.j_max(), scratch, out);
}

}  // namespace iamatree::descriptors
