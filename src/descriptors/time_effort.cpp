#include "descriptors/time_effort.h"

namespace iamatree::descriptors {

void aggregated_acceleration(const Kinematics& kin, const JointSet& joints,
                             std::vector<double>& per_frame) {
    per_frame.resize(static_cast<std::size_t>(kin.frames));
    for (int k = 0; k < kin.frames; ++k) {
        double s = 0.0;  // Σ_i α_i ‖a_i(k)‖
        for (int q = 0; q < joints.size(); ++q)
            s += joints.alpha[q] * glm::length(kin.acc(k, joints.index[q]));
        per_frame[static_cast<std::size_t>(k)] = s;
    }
}

void time_effort(const Kinematics& kin, const std::vector<double>& per_frame, int T,
                 WindowAlign align, WindowScratch& scratch, std::vector<double>& out) {
    windowed_mean(per_frame, T, align, kin.va_min(), kin.va_max(), scratch, out);
}

}  // namespace iamatree::descriptors
