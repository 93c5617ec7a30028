// [[tree]] tables of a scene file (docs/SCENES.md "Trees").
#include "scene/tree_spec.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace fs = std::filesystem;

namespace iamatree::scene {

namespace {

// The default crown: three branches 120 degrees apart, rising at the same angle.
std::vector<BranchSpec> default_branches() {
    std::vector<BranchSpec> b(3);
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * kPi * i / 3.0;
        b[static_cast<std::size_t>(i)].direction =
            glm::normalize(Vec3(std::cos(a), std::sin(a), 0.6));
    }
    return b;
}

BranchSpec parse_branch(const TomlTable& t) {
    BranchSpec b;
    const Vec3 d = t.vec3("direction", b.direction);
    const double len = glm::length(d);
    if (!(len > 1e-9)) t.fail("direction", "must not be the zero vector");
    b.direction = d / len;
    b.length = t.number("length", b.length, 0.01, 100.0);
    b.radius_base = t.number("radius_base", b.radius_base, 1e-4, 10.0);
    b.radius_tip = t.number("radius_tip", b.radius_tip, 1e-4, 10.0);
    if (b.radius_tip > b.radius_base) t.fail("radius_tip", "must not exceed radius_base");
    if (b.radius_base >= b.length) t.fail("radius_base", "must be smaller than the branch length");
    t.reject_unknown();
    return b;
}

}  // namespace

TreeSpec parse_tree_spec(const TomlTable& t, const std::string& scene_dir) {
    TreeSpec s;
    s.source_line = t.line();
    const std::string motion = t.required_string("motion");
    s.motion = existing_scene_file(t, "motion", motion, scene_dir);
    s.name = t.string("name", fs::path(motion).stem().string());
    if (s.name.empty()) t.fail("name", "must not be empty");
    const std::string cal = t.string("calibration", "scene");
    s.calibration.line = t.line_of("calibration");
    if (cal.rfind("set:", 0) == 0) {
        s.calibration.kind = CalibrationSource::Kind::Set;
        s.calibration.set = cal.substr(4);
        if (s.calibration.set.empty())
            t.fail("calibration", "\"set:\" needs the name of a [[calibration_set]] (set:NAME)");
    } else if (cal != "scene") {
        s.calibration.kind = CalibrationSource::Kind::File;
        s.calibration.file = existing_scene_file(t, "calibration", cal, scene_dir);
    }
    s.options = read_motion_option_values(t, scene_dir);
    const std::string mapping = t.string("mapping", "");
    s.mapping = mapping.empty() ? "" : existing_scene_file(t, "mapping", mapping, scene_dir);
    const std::string palette = t.string("palette", "");
    s.palette = palette.empty() ? "" : existing_scene_file(t, "palette", palette, scene_dir);
    s.position = t.vec3("position", s.position);
    s.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, INT64_MAX));
    s.bark_material = t.string("bark_material", s.bark_material);
    s.leaf_material = t.string("leaf_material", s.leaf_material);
    if (s.bark_material.empty()) t.fail("bark_material", "must not be empty");
    if (s.leaf_material.empty()) t.fail("leaf_material", "must not be empty");

    if (auto trunk = t.table("trunk")) {
        s.trunk_height = trunk->number("height", s.trunk_height, 0.05, 100.0);
        s.trunk_radius_base = trunk->number("radius_base", s.trunk_radius_base, 1e-4, 10.0);
        s.trunk_radius_top = trunk->number("radius_top", s.trunk_radius_top, 1e-4, 10.0);
        if (s.trunk_radius_top > s.trunk_radius_base)
            trunk->fail("radius_top", "must not exceed radius_base");
        if (s.trunk_radius_base >= s.trunk_height)
            trunk->fail("radius_base", "must be smaller than the height");
        trunk->reject_unknown();
    }
    const auto branches = t.table_array("branch");
    if (branches.empty()) {
        s.branches = default_branches();
    } else {
        if (branches.size() != 3)
            t.fail("branch",
                   "expected exactly 3 [[tree.branch]] tables (the paper's three branches), got " +
                       std::to_string(branches.size()));
        for (const auto& b : branches) s.branches.push_back(parse_branch(b));
    }
    if (auto leaves = t.table("leaves")) {
        s.leaves.rate_max = leaves->number("rate_max", s.leaves.rate_max, 0.0, 10000.0);
        s.leaves.birth_radius = leaves->number("birth_radius", s.leaves.birth_radius, 0.0, 10.0);
        s.leaves.size = leaves->number("size", s.leaves.size, 1e-4, 10.0);
        s.leaves.lifetime_s = leaves->number("lifetime_s", s.leaves.lifetime_s, 0.0, 60.0);
        leaves->reject_unknown();
    }
    // Tips must stay above the ground, or leaves are born dead.
    for (std::size_t i = 0; i < s.branches.size(); ++i) {
        const Vec3 tip =
            Vec3(0.0, 0.0, s.trunk_height) + s.branches[i].direction * s.branches[i].length;
        if (tip.z <= 0.0)
            throw_input_error(t.file(), branches.empty() ? s.source_line : branches[i].line(),
                              "branch " + std::to_string(i) + " ends below the ground (tip z = " +
                                  std::to_string(tip.z) + " m above the trunk base)");
    }
    t.reject_unknown();
    return s;
}

}  // namespace iamatree::scene
