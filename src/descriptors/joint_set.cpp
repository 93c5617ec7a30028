#include "descriptors/joint_set.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/strings.h"

namespace iamatree::descriptors {
namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

bool is_end_site_or_finger(const motion::Motion& m, int point) {
    using motion::Role;
    for (Role r : {Role::HeadTop, Role::LeftHandTip, Role::RightHandTip, Role::LeftToeTip,
                   Role::RightToeTip})
        if (m.role(r) == point) return true;
    const std::string n = lower(m.point_names[point]);
    if (n.find("end") != std::string::npos || n.find("site") != std::string::npos ||
        ends_with(n, "_tip") || ends_with(n, "top"))
        return true;
    for (const char* f : {"finger", "thumb", "index", "middle", "ring", "pinky", "little"})
        if (n.find(f) != std::string::npos) return true;
    return false;
}

JointSet uniform_joints(const std::vector<int>& points) {
    JointSet s;
    for (int p : points)
        if (p >= 0) s.index.push_back(p);
    s.alpha.assign(s.index.size(),
                   s.index.empty() ? 0.0 : 1.0 / static_cast<double>(s.index.size()));
    return s;
}

JointSet skeleton_joints(const motion::Motion& m) {
    std::vector<int> pts;
    for (int i = 0; i < m.point_count(); ++i)
        if (!is_end_site_or_finger(m, i)) pts.push_back(i);
    if (pts.empty()) throw_input_error(m.source, 0, "motion has no skeleton joints to analyse");
    return uniform_joints(pts);
}

void reweight(JointSet& set, const std::vector<double>& w) {
    double sum = 0.0;
    for (int i : set.index) sum += w.at(static_cast<std::size_t>(i));
    if (!(sum > 0.0)) throw_input_error("", 0, "mass weights of the joint set sum to zero");
    for (int q = 0; q < set.size(); ++q)
        set.alpha[q] = w[static_cast<std::size_t>(set.index[q])] / sum;
}

}  // namespace iamatree::descriptors
