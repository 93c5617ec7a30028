#include "motion/marker_set.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "core/strings.h"

namespace iamatree::motion {

namespace detail {
// Generated at build time from motions/markersets/*.toml (src/motion/c3d.cmake).
struct EmbeddedMarkerSet {
    const char* stem;
    const char* text;
};
extern const EmbeddedMarkerSet kEmbeddedMarkerSets[];
extern const int kEmbeddedMarkerSetCount;
}  // namespace detail

namespace {

// Iterative glob with backtracking to the last '*': linear-ish, no recursion.
bool glob(std::string_view p, std::string_view s) {
    std::size_t pi = 0, si = 0, star = std::string_view::npos, mark = 0;
    while (si < s.size()) {
        if (pi < p.size() && (p[pi] == '?' || lower(p[pi]) == lower(s[si]))) {
            ++pi;
            ++si;
        } else if (pi < p.size() && p[pi] == '*') {
            star = pi++;
            mark = si;
        } else if (star != std::string_view::npos) {
            pi = star + 1;
            si = ++mark;
        } else {
            return false;
        }
    }
    while (pi < p.size() && p[pi] == '*') ++pi;
    return pi == p.size();
}

std::vector<std::string> split_alternatives(const std::string& s) {
    std::vector<std::string> out;
    std::size_t b = 0;
    while (true) {
        const std::size_t e = s.find('|', b);
        out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
        if (e == std::string::npos) break;
        b = e + 1;
    }
    return out;
}

}  // namespace

const std::vector<Role>& required_roles() {
    static const std::vector<Role> roles = {
        Role::Pelvis,    Role::Neck,       Role::Head,      Role::LeftShoulder, Role::RightShoulder,
        Role::LeftElbow, Role::RightElbow, Role::LeftHand,  Role::RightHand,    Role::LeftHip,
        Role::RightHip,  Role::LeftKnee,   Role::RightKnee, Role::LeftAnkle,    Role::RightAnkle,
        Role::LeftToe,   Role::RightToe};
    return roles;
}

std::string role_list(const std::vector<Role>& roles) {
    std::string s;
    for (Role r : roles) {
        if (!s.empty()) s += ", ";
        s += role_name(r);
    }
    return s;
}

bool label_matches(std::string_view pattern, std::string_view label) {
    if (glob(pattern, label)) return true;
    if (pattern.find(':') == std::string_view::npos) {
        const std::size_t c = label.rfind(':');
        if (c != std::string_view::npos) return glob(pattern, label.substr(c + 1));
    }
    return false;
}

MarkerSet parse_marker_set(const TomlDocument& doc, const std::string& source) {
    const TomlTable root = doc.root();
    MarkerSet set;
    set.source = source;
    set.name = root.required_string("name");
    set.description = root.string("description", "");
    const TomlTable roles = root.required_table("roles");
    for (const auto& [key, node] : roles.raw()) {
        const std::string k(key.str());
        const auto role = role_from_name(k);
        if (!role)
            roles.fail(k,
                       "unknown role (expected a role name such as pelvis, left_hand, head_top)");
        RoleDefinition def;
        def.role = *role;
        def.line = roles.line_of(k);
        std::vector<std::string> markers;
        std::vector<double> weights;
        if (node.is_table()) {
            const TomlTable t = *roles.table(k);
            markers = t.string_array("markers");
            weights = t.number_array("weights");
            t.reject_unknown();
            if (!weights.empty() && weights.size() != markers.size())
                roles.fail(k, "has " + std::to_string(weights.size()) + " weights for " +
                                  std::to_string(markers.size()) +
                                  " markers (expected one per marker)");
        } else {
            markers = roles.string_array(k);
        }
        if (markers.empty())
            roles.fail(k, "lists no markers (expected an array of label patterns)");
        double sum = 0.0;
        for (std::size_t i = 0; i < markers.size(); ++i) {
            MarkerTerm term;
            term.alternatives = split_alternatives(markers[i]);
            for (const auto& a : term.alternatives)
                if (a.empty()) roles.fail(k, "has an empty marker pattern");
            term.weight = weights.empty() ? 1.0 : weights[i];
            if (term.weight < 0.0) def.affine = true;
            sum += term.weight;
            def.terms.push_back(std::move(term));
        }
        // The weights define a point only if they sum to 1 (affine); equal weights are normalised.
        if (!weights.empty() && std::fabs(sum - 1.0) > 1e-6)
            roles.fail(k, "weights sum to " + std::to_string(sum) + " (expected 1)");
        if (weights.empty())
            for (auto& t : def.terms) t.weight = 1.0 / static_cast<double>(def.terms.size());
        for (const auto& other : set.roles)
            if (other.role == def.role) roles.fail(k, "is defined twice");
        set.roles.push_back(std::move(def));
    }
    roles.reject_unknown();
    root.reject_unknown();
    return set;
}

MarkerSet load_marker_set_file(const std::string& path) {
    return parse_marker_set(parse_toml_file(path), path);
}

const std::vector<MarkerSet>& builtin_marker_sets() {
    static const std::vector<MarkerSet> sets = [] {
        std::vector<MarkerSet> v;
        for (int i = 0; i < detail::kEmbeddedMarkerSetCount; ++i) {
            const auto& e = detail::kEmbeddedMarkerSets[i];
            const std::string name = std::string("motions/markersets/") + e.stem + ".toml";
            v.push_back(parse_marker_set(parse_toml_string(e.text, name), "builtin"));
        }
        std::sort(v.begin(), v.end(),
                  [](const MarkerSet& a, const MarkerSet& b) { return a.name < b.name; });
        return v;
    }();
    return sets;
}

MarkerSetMatch match_marker_set(const MarkerSet& set, const std::vector<std::string>& labels) {
    MarkerSetMatch m;
    m.set = &set;
    for (const auto& def : set.roles) {
        MarkerSetMatch::RoleMarkers rm{def.role, {}, {}, def.affine};
        bool all = true;
        for (const auto& term : def.terms) {
            ++m.terms_total;
            int found = -1;
            for (const auto& alt : term.alternatives) {
                for (std::size_t i = 0; i < labels.size() && found < 0; ++i)
                    if (label_matches(alt, labels[i])) found = static_cast<int>(i);
                if (found >= 0) break;
            }
            if (found >= 0) {
                ++m.terms_matched;
                rm.markers.push_back(found);
                rm.weights.push_back(term.weight);
            } else {
                all = false;
            }
        }
        if (all) m.roles.push_back(std::move(rm));
    }
    for (Role r : required_roles()) {
        bool have = false;
        for (const auto& rm : m.roles) have = have || rm.role == r;
        if (!have) m.missing_required.push_back(r);
    }
    return m;
}

MarkerSetMatch choose_marker_set(const std::vector<MarkerSet>& sets,
                                 const std::vector<std::string>& labels) {
    MarkerSetMatch best;
    auto better = [](const MarkerSetMatch& a, const MarkerSetMatch& b) {
        // Complete beats partial; then coverage; then more roles; ties keep the earlier (name
        // order).
        if (!b.set) return true;
        if (a.complete() != b.complete()) return a.complete();
        if (a.coverage() != b.coverage()) return a.coverage() > b.coverage();
        return a.roles.size() > b.roles.size();
    };
    for (const auto& s : sets) {
        MarkerSetMatch m = match_marker_set(s, labels);
        if (m.roles.empty()) continue;
        if (better(m, best)) best = std::move(m);
    }
    return best;
}

}  // namespace iamatree::motion
