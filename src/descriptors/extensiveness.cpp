#include "descriptors/extensiveness.h"

namespace iamatree::descriptors {

void extensiveness(const SeriesView& x, const std::vector<Vec3>& com,
                   const std::vector<int>& effectors, std::vector<double>& out) {
    out.resize(static_cast<std::size_t>(x.frames));
    const double inv = effectors.empty() ? 0.0 : 1.0 / static_cast<double>(effectors.size());
    for (int k = 0; k < x.frames; ++k) {
        const Vec3& c = com[static_cast<std::size_t>(k)];
        double sum = 0.0;  // Σ_e ‖x_e − CoM‖
        for (int e : effectors) sum += glm::length(x.at(k, e) - c);
        out[static_cast<std::size_t>(k)] = sum * inv;
    }
}

}  // namespace iamatree::descriptors
