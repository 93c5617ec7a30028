// "Adding a mapped parameter is one row in IAT_CONTROL_FIELDS" (docs/ARCHITECTURE.md "How to"):
// every check here walks the rows with for_each_control_field, so a new row is covered without
// editing this file, and a row that the cache, lerp or the name tables forgot makes it fail.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <type_traits>

#include "mapping/control_fields.h"
#include "mapping/controls.h"
#include "sim/cache.h"
#include "support/test_support.h"

namespace iamatree::sim {
namespace {

using mapping::ControlSample;
using mapping::Parameter;

template <class Member>
using FieldType = std::remove_cvref_t<decltype(ControlSample{}.*Member{})>;

// Every field a value no other field (nor any neutral value) has: k + 1/8, k + 3/8, … with k
// counting components, all exactly representable.
ControlSample distinct_sample(double base) {
    ControlSample s;
    double k = base;
    mapping::for_each_control_field([&](Parameter, auto member) {
        using T = FieldType<decltype(member)>;
        if constexpr (std::is_same_v<T, Vec3>) {
            s.*member = Vec3(k + 0.125, k + 1.375, k + 2.625);
            k += 3;
        } else {
            static_assert(std::is_same_v<T, double>, "a new field type needs a case here");
            s.*member = k + 0.125;
            k += 1;
        }
    });
    return s;
}

int field_count() {
    int n = 0;
    mapping::for_each_control_field([&](Parameter, auto) { ++n; });
    return n;
}

CacheHeader one_tree() {
    CacheHeader d;
    d.trees = {TreeInfo{}};
    return d;
}

std::vector<FrameRecord> one_frame(const ControlSample& controls) {
    FrameRecord f;
    TreeState t;
    t.controls = controls;
    f.trees = {t};
    f.births.resize(1);
    return {f};
}

TEST(ControlFields, EveryFieldSurvivesTheBinaryCache) {
    const ControlSample in = distinct_sample(10.0);
    const std::string path = (test::temp_dir() / "fields.cache").string();
    write_cache_binary(one_tree(), one_frame(in), path);
    const auto back = CacheReader::open(path);
    ASSERT_EQ(back->frame_count(), 1);
    const FrameState f = back->state(0);
    ASSERT_EQ(f.trees.size(), 1u);
    const ControlSample& out = f.trees[0].controls;
    const ControlSample neutral;
    mapping::for_each_control_field([&](Parameter p, auto member) {
        EXPECT_NE(in.*member, neutral.*member) << enum_name(p) << ": the fill must differ";
        EXPECT_EQ(out.*member, in.*member) << enum_name(p) << " is not in the binary cache";
    });
}

TEST(ControlFields, JsonCacheHasOneKeyPerFieldNamedByTheTable) {
    const ControlSample in = distinct_sample(100.0);
    const std::string path = (test::temp_dir() / "fields.json").string();
    write_cache_json(one_tree(), MemoryFrames(one_frame(in), 200.0), path);
    std::ifstream file(path);
    const nlohmann::json root = nlohmann::json::parse(file);
    const nlohmann::json& controls = root.at("frames").at(0).at("trees").at(0).at("controls");
    EXPECT_EQ(static_cast<int>(controls.size()), field_count());
    mapping::for_each_control_field([&](Parameter p, auto member) {
        const std::string key(enum_name(p));
        ASSERT_TRUE(controls.contains(key)) << key << " is not in the JSON cache";
        const auto& v = in.*member;
        if constexpr (std::is_same_v<FieldType<decltype(member)>, Vec3>) {
            EXPECT_EQ(controls[key], nlohmann::json::array({v.x, v.y, v.z})) << key;
        } else {
            EXPECT_EQ(controls[key].get<double>(), v) << key;
        }
    });
}

TEST(ControlFields, NameTablesAndComponentsCoverEveryRow) {
    const std::vector<std::string> names = enum_choices<Parameter>();
    ASSERT_EQ(static_cast<int>(names.size()), field_count());
    std::set<std::string> seen;
    int i = 0;
    mapping::for_each_control_field([&](Parameter p, auto member) {
        const std::string name(enum_name(p));
        EXPECT_FALSE(name.empty());
        EXPECT_EQ(names[static_cast<std::size_t>(i++)], name) << "table order = row order";
        EXPECT_TRUE(seen.insert(name).second) << name << " is listed twice";
        EXPECT_EQ(enum_from_name<Parameter>(name), p) << name;
        const bool vector = std::is_same_v<FieldType<decltype(member)>, Vec3>;
        EXPECT_EQ(mapping::parameter_components(p), vector ? 3 : 1) << name;
    });
}

TEST(ControlFields, LerpInterpolatesEveryField) {
    const ControlSample a = distinct_sample(0.0), b = distinct_sample(64.0);
    const ControlSample mid = mapping::lerp(a, b, 0.5);
    mapping::for_each_control_field([&](Parameter p, auto member) {
        EXPECT_EQ(mid.*member, (a.*member + b.*member) * 0.5) << enum_name(p);
    });
}

}  // namespace
}  // namespace iamatree::sim
