// The whole pipeline on real captures (skips without ../shared): finite, deterministic, cache
// round trip, and happy vs sad trees differing in the directions the mapping implies.
#include "pipeline/scene_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "descriptors/analysis.h"
#include "motion/load_motion.h"
#include "scene/scene.h"
#include "sim/cache.h"
#include "sim/frame_compare.h"
#include "support/test_support.h"

namespace iamatree::pipeline {
namespace {

std::vector<scene::TreeSpec> two_trees(const std::filesystem::path& happy,
                                       const std::filesystem::path& sad) {
    const auto dir = test::temp_dir();
    std::ofstream(dir / "s.toml") << "[[tree]]\nname = \"happy\"\nmotion = \"" << happy.string()
                                  << "\"\n[[tree]]\nname = \"sad\"\nmotion = \"" << sad.string()
                                  << "\"\nposition = [2, 0, 0]\n";
    return scene::load_scene((dir / "s.toml").string()).trees;
}

struct TreeStats {
    double expansion = 0, curvature = 0, leaf_speed = 0, leaf_count = 0;
};

TreeStats stats(const SceneAnimation& a, int tree) {
    TreeStats s;
    double speed_n = 0;
    for (int f = 0; f < a.frame_count(); ++f) {
        const sim::FrameState frame = a.state(f);
        const sim::TreeState& t = frame.trees[static_cast<std::size_t>(tree)];
        for (int b = 0; b < 3; ++b)
            s.expansion += glm::length(t.particles[static_cast<std::size_t>(sim::kTip0 + b)] -
                                       t.particles[sim::kApex]) /
                           3;
        s.curvature += std::abs(t.splines[0].m1.z);
        s.leaf_count += static_cast<double>(t.leaves.size());
        for (const auto& l : t.leaves) s.leaf_speed += glm::length(l.velocity), ++speed_n;
    }
    s.expansion /= a.frame_count();
    s.curvature /= a.frame_count();
    s.leaf_count /= a.frame_count();
    s.leaf_speed /= std::max(1.0, speed_n);
    return s;
}

double mean_column(const std::filesystem::path& motion, const std::string& column) {
    const auto t = descriptors::analyze_motion(motion::load_motion(motion.string()), {});
    double sum = 0;
    int n = 0;
    for (double v : t.column(column))
        if (std::isfinite(v)) sum += v, ++n;
    return sum / n;
}

TEST(SceneAnimation, HappyAndSadTreesDifferAsTheMappingImplies) {
    IAT_REQUIRE_SHARED(happy, "motions/bandai/dataset-1_bow_happy_001.bvh");
    IAT_REQUIRE_SHARED(sad, "motions/bandai/dataset-1_bow_sad_001.bvh");
    const SceneAnimation a = SceneAnimation::simulate(two_trees(happy, sad), {});
    ASSERT_GT(a.frame_count(), 50);
    for (int f = 0; f < a.frame_count(); ++f) ASSERT_TRUE(sim::all_finite(a.state(f))) << f;
    const TreeStats h = stats(a, 0), s = stats(a, 1);
    auto sign = [](double x) { return x > 0 ? 1 : -1; };
    // Bigger bounding volume -> more expansion; more Time Effort -> faster, more leaves;
    // m1.z follows Shape Directional (whichever way the captures go).
    EXPECT_EQ(sign(h.expansion - s.expansion),
              sign(mean_column(happy, "bounding_volume") - mean_column(sad, "bounding_volume")));
    EXPECT_EQ(sign(h.curvature - s.curvature), sign(mean_column(happy, "shape_directional") -
                                                    mean_column(sad, "shape_directional")));
    EXPECT_EQ(sign(h.leaf_speed - s.leaf_speed),
              sign(mean_column(happy, "time_effort") - mean_column(sad, "time_effort")));
    EXPECT_EQ(sign(h.leaf_count - s.leaf_count),
              sign(mean_column(happy, "time_effort_1") - mean_column(sad, "time_effort_1")));
    EXPECT_GT(h.leaf_count, 1.0);
    EXPECT_GT(s.leaf_count, 0.0);
    std::printf("happy: expansion %.4f m, |m1.z| %.3f, leaf speed %.3f m/s, live leaves %.1f\n",
                h.expansion, h.curvature, h.leaf_speed, h.leaf_count);
    std::printf("sad:   expansion %.4f m, |m1.z| %.3f, leaf speed %.3f m/s, live leaves %.1f\n",
                s.expansion, s.curvature, s.leaf_speed, s.leaf_count);
}

TEST(SceneAnimation, DeterministicAndTheCacheRoundTrips) {
    IAT_REQUIRE_SHARED(happy, "motions/bandai/dataset-1_bye_happy_001.bvh");
    IAT_REQUIRE_SHARED(sad, "motions/bandai/dataset-1_bye_angry_001.bvh");
    const auto trees = two_trees(happy, sad);
    const SceneAnimation a = SceneAnimation::simulate(trees, {});
    const SceneAnimation b = SceneAnimation::simulate(trees, {});
    const auto dir = test::temp_dir();
    a.write_cache((dir / "a.cache").string());
    b.write_cache((dir / "b.cache").string());
    std::ifstream fa(dir / "a.cache", std::ios::binary), fb(dir / "b.cache", std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(fa)), {}),
        sb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_EQ(sa, sb);
    // Reading frame N from the cache gives the simulated state, bit for bit, leaves included.
    const SceneAnimation r = SceneAnimation::read_cache((dir / "a.cache").string());
    ASSERT_EQ(r.frame_count(), a.frame_count());
    const int n = a.frame_count() / 2;
    for (int f : {0, 1, n, a.frame_count() - 1}) sim::expect_identical(a.state(f), r.state(f));
    EXPECT_GT(a.state(n).trees[0].leaves.size(), 10u);
    const auto g = r.frame_geometry(n);
    EXPECT_EQ(g.trees.size(), 2u);
    EXPECT_THROW(r.state(r.frame_count()), Error);
    // A render of frame 40 stops there: the same frame, the animation's length still known.
    AnimationOptions upto;
    upto.last_frame = 40;
    const SceneAnimation c = SceneAnimation::simulate(trees, upto);
    EXPECT_EQ(c.frame_count(), a.frame_count());
    sim::expect_identical(c.state(40), a.state(40));
    EXPECT_THROW(c.state(41), Error);
    EXPECT_THROW(c.write_cache((dir / "c.cache").string()), Error);
}

TEST(SceneAnimation, AnExplodingMappingIsReportedNotCached) {
    IAT_REQUIRE_SHARED(happy, "motions/bandai/dataset-1_bow_happy_001.bvh");
    const auto dir = test::temp_dir();
    // Springs 1e5 times stiffer than the paper's: RK4 at 200 Hz cannot follow them.
    std::ofstream(dir / "stiff.toml")
        << "[[row]]\ndescriptor = \"flow_effort\"\nwindow = 20\n"
           "parameter = \"spring_factor\"\nscaling = \"raw\"\nscale = 1e5\n"
           "range = [1e4, 1e9]\n"
           "[[row]]\ndescriptor = \"com_offset\"\nparameter = \"center_offset\"\n"
           "range = [-0.1, 0.1]\n";
    std::ofstream(dir / "s.toml") << "[[tree]]\nname = \"wild\"\nmotion = \"" << happy.string()
                                  << "\"\nmapping = \"stiff.toml\"\n";
    try {
        SceneAnimation::simulate(scene::load_scene((dir / "s.toml").string()).trees, {});
        FAIL() << "expected the stability guard";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("output frame"), std::string::npos) << m;
        EXPECT_NE(m.find("tree 'wild'"), std::string::npos) << m;
        EXPECT_NE(m.find("spring "), std::string::npos) << m;
    }
}

TEST(SceneAnimation, UnknownTopLevelKeysAreErrors) {
    IAT_REQUIRE_SHARED(happy, "motions/bandai/dataset-1_bow_happy_001.bvh");
    const auto dir = test::temp_dir();
    std::ofstream(dir / "s.toml")
        << "title = \"t\"\nbogus = 1\n[camera]\nfov = 3\n[render]\nspp = 4\n[[tree]]\nmotion = \""
        << happy.string() << "\"\n";
    try {
        scene::load_scene((dir / "s.toml").string());
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("s.toml:2"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace iamatree::pipeline
