#pragma once
// Marker sets: how a marker-only capture (C3D) gets body roles. A set maps each role to a
// weighted combination of markers found by label pattern; the role's point per frame is the
// weighted mean of the markers valid in that frame (an affine combination when weights are
// negative, e.g. a head top extrapolated above the head). File format: docs/C3D.md.
#include <string>
#include <string_view>
#include <vector>

#include "core/toml_reader.h"
#include "motion/motion.h"

namespace iamatree::motion {

struct MarkerTerm {
    std::vector<std::string> alternatives;  // "LPSI|SACR" -> {"LPSI", "SACR"}: first match wins
    double weight = 1.0;
};

struct RoleDefinition {
    Role role = Role::Root;
    std::vector<MarkerTerm> terms;
    bool affine = false;  // some weight negative: every marker must be valid in a frame
    int line = 0;
};

struct MarkerSet {
    std::string name;
    std::string description;
    std::string source;  // file path or "builtin"
    std::vector<RoleDefinition> roles;
};

// Roles a marker set must supply for the descriptors (whole-body CoM, extremities).
const std::vector<Role>& required_roles();

MarkerSet parse_marker_set(const TomlDocument& doc, const std::string& source);
MarkerSet load_marker_set_file(const std::string& path);
// The sets shipped in motions/markersets/, embedded in the binary at build time (name order).
const std::vector<MarkerSet>& builtin_marker_sets();

// Case-insensitive glob (* and ?). A pattern without ':' also matches the part of the label
// after its last ':' (Vicon subject prefixes "Subject:LASI").
bool label_matches(std::string_view pattern, std::string_view label);

struct MarkerSetMatch {
    const MarkerSet* set = nullptr;
    struct RoleMarkers {
        Role role;
        std::vector<int> markers;  // label index per term
        std::vector<double> weights;
        bool affine = false;
    };
    std::vector<RoleMarkers> roles;  // roles whose every term matched a label
    std::vector<Role> missing_required;
    int terms_total = 0, terms_matched = 0;
    double coverage() const {
        return terms_total ? static_cast<double>(terms_matched) / terms_total : 0.0;
    }
    bool complete() const { return missing_required.empty(); }
};

MarkerSetMatch match_marker_set(const MarkerSet& set, const std::vector<std::string>& labels);

// Auto choice: among `sets`, the best coverage that supplies every required role; if none
// does, the best partial match (complete() == false). set == nullptr when nothing matched.
MarkerSetMatch choose_marker_set(const std::vector<MarkerSet>& sets,
                                 const std::vector<std::string>& labels);

// "a, b, c" of role names.
std::string role_list(const std::vector<Role>& roles);

}  // namespace iamatree::motion
