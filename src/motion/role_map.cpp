#include "motion/role_map.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.h"
#include "core/strings.h"
#include "core/toml_reader.h"

namespace iamatree::motion {
namespace {

// Limb kinds a side-qualified name can denote.
enum class Limb {
    None,
    Clavicle,
    ShoulderAmbiguous,
    Shoulder,
    Elbow,
    Hand,
    Hip,
    Knee,
    Ankle,
    Toe,
    ToeTip
};

Limb limb_of(const std::string& base) {
    static const std::pair<const char*, Limb> kAliases[] = {
        {"collar", Limb::Clavicle}, {"clavicle", Limb::Clavicle},
        {"clav", Limb::Clavicle},   {"shoulder", Limb::ShoulderAmbiguous},
        {"arm", Limb::Shoulder},    {"upperarm", Limb::Shoulder},
        {"uparm", Limb::Shoulder},  {"humerus", Limb::Shoulder},
        {"forearm", Limb::Elbow},   {"lowerarm", Limb::Elbow},
        {"lowarm", Limb::Elbow},    {"elbow", Limb::Elbow},
        {"hand", Limb::Hand},       {"wrist", Limb::Hand},
        {"upleg", Limb::Hip},       {"upperleg", Limb::Hip},
        {"thigh", Limb::Hip},       {"hip", Limb::Hip},
        {"femur", Limb::Hip},       {"leg", Limb::Knee},
        {"lowerleg", Limb::Knee},   {"lowleg", Limb::Knee},
        {"shin", Limb::Knee},       {"knee", Limb::Knee},
        {"calf", Limb::Knee},       {"tibia", Limb::Knee},
        {"foot", Limb::Ankle},      {"ankle", Limb::Ankle},
        {"toebase", Limb::Toe},     {"toes", Limb::Toe},
        {"toe", Limb::Toe},         {"ball", Limb::Toe},
        {"toeend", Limb::ToeTip},   {"toetip", Limb::ToeTip},
        {"toesend", Limb::ToeTip}};
    for (const auto& [alias, limb] : kAliases)
        if (base == alias) return limb;
    return Limb::None;
}

bool is_separator(char c) { return c == '_' || c == '-' || c == '.' || c == ' ' || c == '|'; }

std::string strip_separators(const std::string& s) {
    std::string out;
    for (char c : s)
        if (!is_separator(c)) out += c;
    return out;
}

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool ends_with(const std::string& s, const std::string& p) {
    return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

// The skeleton with its derived structure, computed once (nodes are in depth-first pre-order,
// so a subtree is the contiguous range [i, end[i])). Keeps role mapping O(n) per query even on
// large malformed hierarchies.
struct Tree {
    explicit Tree(const std::vector<SkeletonNode>& nodes) : v(&nodes) {
        const int n = static_cast<int>(nodes.size());
        kids.resize(n);
        depth.assign(n, 0);
        end.assign(n, 0);
        point_below.assign(n, 0);
        for (int i = 0; i < n; ++i) {
            const int p = nodes[i].parent;
            if (p >= 0 && p < i) {
                kids[p].push_back(i);
                depth[i] = depth[p] + 1;
            }
        }
        for (int i = n - 1; i >= 0; --i) {
            int e = i + 1;
            for (int k : kids[i]) e = std::max(e, end[k]);
            end[i] = e;
            for (int k : kids[i])
                if (nodes[k].is_point || point_below[k]) point_below[i] = 1;
        }
    }
    const SkeletonNode& operator[](int i) const { return (*v)[i]; }
    std::size_t size() const { return v->size(); }
    const std::vector<SkeletonNode>* v;
    std::vector<std::vector<int>> kids;
    std::vector<int> depth, end;
    std::vector<char> point_below;
};

const std::vector<int>& children_of(const Tree& t, int i) { return t.kids[i]; }
int depth_of(const Tree& t, int i) { return t.depth[i]; }
bool is_ancestor(const Tree& t, int anc, int i) { return anc < i && i < t.end[anc]; }

// Deepest tip below `i` (an End Site that is a body point, or a point with no point below it,
// e.g. Mixamo "HeadTop_End" over a zero-length End Site); -1 if none.
int deepest_end_site(const Tree& t, int i) {
    int best = -1, best_depth = -1;
    for (int k = i + 1; k < t.end[i]; ++k) {
        if (!t[k].is_point || t.point_below[k]) continue;
        if (t.depth[k] > best_depth) {
            best = k;
            best_depth = t.depth[k];
        }
    }
    return best;
}

// Sets roles[r] = node unless the role is already set or the node already has another role.
void set_role(RoleArray& roles, Role r, int node) {
    if (node < 0 || roles[static_cast<int>(r)] >= 0) return;
    // Root may share its point with the pelvis; every other role has its own point.
    for (int k = 0; k < kRoleCount; ++k)
        if (k != static_cast<int>(Role::Root) && roles[k] == node) return;
    roles[static_cast<int>(r)] = node;
}

Role side_role(Limb limb, char side) {
    const bool left = side == 'L';
    switch (limb) {
        case Limb::Clavicle:
            return left ? Role::LeftClavicle : Role::RightClavicle;
        case Limb::Shoulder:
            return left ? Role::LeftShoulder : Role::RightShoulder;
        case Limb::Elbow:
            return left ? Role::LeftElbow : Role::RightElbow;
        case Limb::Hand:
            return left ? Role::LeftHand : Role::RightHand;
        case Limb::Hip:
            return left ? Role::LeftHip : Role::RightHip;
        case Limb::Knee:
            return left ? Role::LeftKnee : Role::RightKnee;
        case Limb::Ankle:
            return left ? Role::LeftAnkle : Role::RightAnkle;
        case Limb::Toe:
            return left ? Role::LeftToe : Role::RightToe;
        case Limb::ToeTip:
            return left ? Role::LeftToeTip : Role::RightToeTip;
        default:
            return Role::Count;
    }
}

void map_by_name(const Tree& nodes, RoleArray& roles) {
    const int n = static_cast<int>(nodes.size());
    std::vector<NameParts> parts(n);
    for (int i = 0; i < n; ++i) parts[i] = split_joint_name(nodes[i].name);
    // Candidates in order of depth (closest to the root first: "Neck" before "Neck1").
    std::vector<int> order;
    for (int i = 0; i < n; ++i)
        if (nodes[i].is_point) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return depth_of(nodes, a) < depth_of(nodes, b); });
    // Centre line.
    for (const char* alias : {"hips", "pelvis", "hip", "root"})
        for (int i : order)
            if (parts[i].side == 0 && parts[i].base == alias) set_role(roles, Role::Pelvis, i);
    for (const char* alias : {"neck", "neck1", "neck0"})
        for (int i : order)
            if (parts[i].side == 0 && parts[i].base == alias) set_role(roles, Role::Neck, i);
    for (int i : order)
        if (parts[i].side == 0 && parts[i].base == "head") set_role(roles, Role::Head, i);
    for (const char* alias : {"chest", "upperchest", "thorax", "chest1", "spine2"})
        for (int i : order)
            if (parts[i].side == 0 && parts[i].base == alias) set_role(roles, Role::Chest, i);
    for (const char* alias :
         {"lowerback", "spine", "abdomen", "spine0", "spine1", "torso", "waist"})
        for (int i : order)
            if (parts[i].side == 0 && parts[i].base == alias) set_role(roles, Role::Spine, i);
    // Sides. "shoulder" is the clavicle when the same side also has an arm/upper-arm joint
    // below it (CMU LeftShoulder > LeftArm, Bandai Shoulder_L > UpperArm_L), else the joint centre.
    for (int i : order) {
        const char side = parts[i].side;
        if (side == 0) continue;
        Limb limb = limb_of(parts[i].base);
        if (limb == Limb::None) continue;
        if (limb == Limb::ShoulderAmbiguous) {
            bool arm_below = false, collar = false;
            for (int k = 0; k < n; ++k) {
                if (parts[k].side != side) continue;
                const Limb lk = limb_of(parts[k].base);
                if (lk == Limb::Shoulder && is_ancestor(nodes, i, k)) arm_below = true;
                if (lk == Limb::Clavicle) collar = true;
            }
            limb = (arm_below && !collar) ? Limb::Clavicle : Limb::Shoulder;
        }
        set_role(roles, side_role(limb, side), i);
    }
}

// Chain below `start` following the child that leads to the deepest End Site.
std::vector<int> main_chain(const Tree& nodes, int start) {
    std::vector<int> chain{start};
    const int tip = deepest_end_site(nodes, start);
    if (tip < 0) return chain;
    std::vector<int> up;
    for (int k = tip; k != start && k >= 0; k = nodes[k].parent) up.push_back(k);
    chain.insert(chain.end(), up.rbegin(), up.rend());
    return chain;
}

// Shape fallback for roles names did not give: pelvis = first point with >= 3 child branches;
// the branch containing a >= 3-way fork (the chest) is the upper body, the other two the legs;
// of the chest's branches the one ending highest is the neck/head, the others the arms.
void map_by_shape(const Tree& nodes, const std::vector<Vec3>& pose, RoleArray& roles) {
    const int n = static_cast<int>(nodes.size());
    auto role = [&](Role r) { return roles[static_cast<int>(r)]; };
    auto up = [&](int i) { return i >= 0 && i < static_cast<int>(pose.size()) ? pose[i].z : 0.0; };
    auto branches = [&](int i) {
        std::vector<int> c;
        for (int k : children_of(nodes, i))
            if (nodes[k].is_point || !children_of(nodes, k).empty()) c.push_back(k);
        return c;
    };
    int pelvis = role(Role::Pelvis);
    if (pelvis < 0)
        for (int i = 0; i < n && pelvis < 0; ++i)
            if (nodes[i].is_point && branches(i).size() >= 3) pelvis = i;
    if (pelvis < 0)
        for (int i = 0; i < n && pelvis < 0; ++i)
            if (nodes[i].is_point) pelvis = i;
    if (pelvis < 0) return;
    set_role(roles, Role::Pelvis, pelvis);
    std::vector<int> kids = branches(pelvis);
    if (kids.size() < 3) return;
    // Upper-body branch: contains a node with >= 3 branches; else the one whose tip is highest.
    auto fork_below = [&](int b) {
        for (int k = b; k < n; ++k)
            if ((k == b || is_ancestor(nodes, b, k)) && branches(k).size() >= 3) return k;
        return -1;
    };
    int upper = -1;
    for (int b : kids)
        if (fork_below(b) >= 0 && upper < 0) upper = b;
    if (upper < 0) return;
    std::vector<int> legs;
    for (int b : kids)
        if (b != upper) legs.push_back(b);
    const int chest = fork_below(upper);
    std::vector<int> top = branches(chest);
    if (top.size() < 3 || legs.size() < 2) return;
    // Neck branch: highest tip.
    std::sort(top.begin(), top.end(), [&](int a, int b) {
        const int ta = deepest_end_site(nodes, a), tb = deepest_end_site(nodes, b);
        return up(ta >= 0 ? ta : a) > up(tb >= 0 ? tb : b);
    });
    std::sort(legs.begin(), legs.end(), [&](int a, int b) {
        const int ta = deepest_end_site(nodes, a), tb = deepest_end_site(nodes, b);
        return up(ta >= 0 ? ta : a) < up(tb >= 0 ? tb : b);
    });
    const int neck_branch = top[0];
    std::vector<int> arms(top.begin() + 1, top.begin() + 3);
    legs.resize(2);
    // Skips zero-length joints that coincide with their parent (CMU LHipJoint-like).
    auto skip_coincident = [&](std::vector<int> chain) {
        std::vector<int> out;
        for (std::size_t k = 0; k < chain.size(); ++k) {
            const int i = chain[k];
            const int p = nodes[i].parent;
            if (k + 1 < chain.size() && p >= 0 && p < static_cast<int>(pose.size()) &&
                i < static_cast<int>(pose.size()) && glm::length(pose[i] - pose[p]) < 1e-9)
                continue;
            out.push_back(i);
        }
        return out;
    };
    if (upper != chest) set_role(roles, Role::Spine, upper);
    set_role(roles, Role::Chest, chest);
    {
        std::vector<int> c = skip_coincident(main_chain(nodes, neck_branch));
        // neck ... head [head_top End Site]
        const bool tip = nodes[c.back()].end_site;
        const int joints = static_cast<int>(c.size()) - (tip ? 1 : 0);
        if (joints >= 1) set_role(roles, Role::Neck, c[0]);
        if (joints >= 2) set_role(roles, Role::Head, c[joints - 1]);
        if (tip) set_role(roles, Role::HeadTop, c.back());
    }
    // Forward direction from the feet (toe - ankle), else from nothing: then order by x.
    std::vector<std::vector<int>> leg_chains, arm_chains;
    for (int b : legs) leg_chains.push_back(skip_coincident(main_chain(nodes, b)));
    for (int b : arms) arm_chains.push_back(skip_coincident(main_chain(nodes, b)));
    Vec3 forward(0.0);
    for (const auto& c : leg_chains)
        if (c.size() >= 4) forward += pose[c[3]] - pose[c[2]];
    forward.z = 0.0;
    const Vec3 upv(0, 0, 1);
    const Vec3 left_dir = glm::length(forward) > 1e-12 ? glm::cross(upv, forward) : Vec3(1, 0, 0);
    auto order_lr = [&](std::vector<std::vector<int>>& pair) {
        if (pair.size() < 2 || pair[0].empty() || pair[1].empty()) return;
        const Vec3 d = pose[pair[0][0]] - pose[pair[1][0]];
        Vec3 dd = d;
        if (std::abs(glm::dot(dd, left_dir)) < 1e-12 && pair[0].size() > 1 && pair[1].size() > 1)
            dd = pose[pair[0][1]] - pose[pair[1][1]];
        if (glm::dot(dd, left_dir) < 0) std::swap(pair[0], pair[1]);
    };
    order_lr(leg_chains);
    order_lr(arm_chains);
    static constexpr Role kLeg[2][5] = {
        {Role::LeftHip, Role::LeftKnee, Role::LeftAnkle, Role::LeftToe, Role::LeftToeTip},
        {Role::RightHip, Role::RightKnee, Role::RightAnkle, Role::RightToe, Role::RightToeTip}};
    static constexpr Role kArm[2][5] = {{Role::LeftClavicle, Role::LeftShoulder, Role::LeftElbow,
                                         Role::LeftHand, Role::LeftHandTip},
                                        {Role::RightClavicle, Role::RightShoulder, Role::RightElbow,
                                         Role::RightHand, Role::RightHandTip}};
    for (int s = 0; s < 2; ++s) {
        const auto& c = leg_chains[s];
        const bool tip = nodes[c.back()].end_site;
        const int joints = static_cast<int>(c.size()) - (tip ? 1 : 0);
        for (int k = 0; k < std::min(joints, 4); ++k) set_role(roles, kLeg[s][k], c[k]);
        if (tip) set_role(roles, kLeg[s][4], c.back());
    }
    for (int s = 0; s < 2; ++s) {
        const auto& c = arm_chains[s];
        const bool tip = nodes[c.back()].end_site;
        const int joints = static_cast<int>(c.size()) - (tip ? 1 : 0);
        // 4+ joints: clavicle, shoulder, elbow, hand (fingers below ignored); 3: no clavicle.
        const int first = joints >= 4 ? 0 : 1;
        for (int k = 0; k + first < 4 && k < joints; ++k) set_role(roles, kArm[s][k + first], c[k]);
        if (tip) set_role(roles, kArm[s][4], c.back());
    }
}

// Roles derived from the hierarchy once the main joints are known.
void complete_structurally(const Tree& nodes, RoleArray& roles) {
    auto role = [&](Role r) { return roles[static_cast<int>(r)]; };
    // Root: the topmost body point.
    // Root: the pelvis point, else the topmost body point.
    if (role(Role::Pelvis) >= 0) {
        roles[static_cast<int>(Role::Root)] = role(Role::Pelvis);
    } else if (role(Role::Root) < 0) {
        for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
            if (nodes[i].is_point) {
                roles[static_cast<int>(Role::Root)] = i;
                break;
            }
    }
    if (role(Role::Root) < 0) return;
    const int pelvis = role(Role::Pelvis), neck = role(Role::Neck);
    if (pelvis >= 0 && neck >= 0 && is_ancestor(nodes, pelvis, neck)) {
        std::vector<int> path;  // pelvis (exclusive) .. neck (exclusive)
        for (int p = nodes[neck].parent; p >= 0 && p != pelvis; p = nodes[p].parent)
            path.insert(path.begin(), p);
        if (!path.empty()) set_role(roles, Role::Spine, path.front());
        if (path.size() >= 2) set_role(roles, Role::Chest, path.back());
    }
    auto tip_of = [&](Role joint, Role tip) {
        const int j = role(joint);
        if (j < 0) return;
        const int e = deepest_end_site(nodes, j);
        if (e >= 0) set_role(roles, tip, e);
    };
    tip_of(Role::Head, Role::HeadTop);
    tip_of(Role::LeftHand, Role::LeftHandTip);
    tip_of(Role::RightHand, Role::RightHandTip);
    // Toe: the ankle's only joint child when not named; toe tip below the toe (or the ankle).
    for (auto [ankle, toe, tip] :
         {std::tuple{Role::LeftAnkle, Role::LeftToe, Role::LeftToeTip},
          std::tuple{Role::RightAnkle, Role::RightToe, Role::RightToeTip}}) {
        const int a = role(ankle);
        if (a < 0) continue;
        if (role(toe) < 0) {
            std::vector<int> jc;
            for (int k : children_of(nodes, a))
                if (!nodes[k].end_site && nodes[k].is_point) jc.push_back(k);
            if (jc.size() == 1) set_role(roles, toe, jc[0]);
        }
        tip_of(role(toe) >= 0 ? toe : ankle, tip);
    }
}

}  // namespace

NameParts split_joint_name(const std::string& raw) {
    std::string s = raw;
    if (const auto colon = s.rfind(':'); colon != std::string::npos) s = s.substr(colon + 1);
    s = lower(s);
    for (const char* prefix : {"bip01", "bip001", "b_", "def_", "j_", "jnt_", "joint_"})
        if (starts_with(s, prefix) && s.size() > std::string(prefix).size())
            s = s.substr(std::string(prefix).size());
    while (!s.empty() && is_separator(s.front())) s.erase(s.begin());
    while (!s.empty() && is_separator(s.back())) s.pop_back();
    NameParts out;
    // Separated side tokens: "l_hand", "hand_l", "hand.l", "l hand".
    if (s.size() > 2 && (s[0] == 'l' || s[0] == 'r') && is_separator(s[1])) {
        out.side = s[0] == 'l' ? 'L' : 'R';
        s = s.substr(2);
    } else if (s.size() > 2 && (s.back() == 'l' || s.back() == 'r') &&
               is_separator(s[s.size() - 2])) {
        out.side = s.back() == 'l' ? 'L' : 'R';
        s = s.substr(0, s.size() - 2);
    }
    std::string base = strip_separators(s);
    if (out.side == 0) {
        if (starts_with(base, "left")) {
            out.side = 'L';
            base = base.substr(4);
        } else if (starts_with(base, "right")) {
            out.side = 'R';
            base = base.substr(5);
        } else if (ends_with(base, "left")) {
            out.side = 'L';
            base = base.substr(0, base.size() - 4);
        } else if (ends_with(base, "right")) {
            out.side = 'R';
            base = base.substr(0, base.size() - 5);
        } else if (base.size() > 1 && (base[0] == 'l' || base[0] == 'r') &&
                   limb_of(base.substr(1)) != Limb::None) {
            // "lshoulder", "rhand", "lthigh" (but not "leg" or "root").
            out.side = base[0] == 'l' ? 'L' : 'R';
            base = base.substr(1);
        }
    }
    out.base = base;
    return out;
}

RoleArray map_roles(const std::vector<SkeletonNode>& nodes, const std::vector<Vec3>& pose) {
    RoleArray roles;
    roles.fill(-1);
    const Tree tree(nodes);
    map_by_name(tree, roles);
    complete_structurally(tree, roles);
    static constexpr Role kCore[] = {
        Role::Neck,       Role::Head,      Role::LeftShoulder, Role::RightShoulder, Role::LeftElbow,
        Role::RightElbow, Role::LeftHand,  Role::RightHand,    Role::LeftHip,       Role::RightHip,
        Role::LeftKnee,   Role::RightKnee, Role::LeftAnkle,    Role::RightAnkle};
    bool complete = true;
    for (Role r : kCore) complete = complete && roles[static_cast<int>(r)] >= 0;
    if (!complete) {
        map_by_shape(tree, pose, roles);
        complete_structurally(tree, roles);
    }
    return roles;
}

void apply_role_overrides(const std::string& toml_path, const std::vector<SkeletonNode>& nodes,
                          RoleArray& roles) {
    const TomlDocument doc = parse_toml_file(toml_path);
    const TomlTable root = doc.root();
    const TomlTable table = root.required_table("roles");
    root.reject_unknown();
    for (const auto& [key, value] : table.raw()) {
        const std::string k(key.str());
        const auto role = role_from_name(k);
        if (!role)
            table.fail(k,
                       "unknown role '" + k +
                           "' (expected one of the role names in docs/MOTION.md, e.g. left_hand)");
        const std::string target = table.required_string(k);
        if (target.empty()) {
            roles[static_cast<int>(*role)] = -1;
            continue;
        }
        int found = -1;
        for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
            if (nodes[i].name == target) found = i;
        if (found < 0) table.fail(k, "no joint or End Site named '" + target + "' in the motion");
        if (!nodes[found].is_point)
            table.fail(
                k, "'" + target + "' is not a body point (a dummy root or a zero-length End Site)");
        // A point keeps one role per override: clear any other role that pointed at it by name.
        roles[static_cast<int>(*role)] = found;
    }
    table.reject_unknown();
    // The root role follows the pelvis unless overridden explicitly.
    if (!table.has("root") && roles[static_cast<int>(Role::Pelvis)] >= 0)
        roles[static_cast<int>(Role::Root)] = roles[static_cast<int>(Role::Pelvis)];
}

}  // namespace iamatree::motion
