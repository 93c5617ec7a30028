#include "sim/cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "support/test_support.h"

namespace iamatree::sim {
namespace {

CacheData sample() {
    CacheData d;
    d.fps = 25.0;
    d.rate_hz = 200.0;
    TreeInfo t;
    t.name = "happy";
    t.trunk_p1 = Vec3(0, 0, 1.2);
    t.branch_radius_base = {0.03, 0.031, 0.032};
    t.branch_radius_tip = {0.01, 0.011, 0.012};
    d.trees = {t};
    for (int f = 0; f < 3; ++f) {
        FrameState s;
        s.frame = f;
        s.step = 8 * f;
        s.time_s = f / 25.0;
        TreeState ts;
        ts.particles[1] = Vec3(0.1 * f, 0.2, 1.3);
        ts.splines[2].m1 = Vec3(0, 0, -1.25);
        ts.controls.leaf_rate = 0.3;
        for (int i = 0; i < f; ++i) {
            LeafState l;
            l.id = 1000 + i;
            l.emitter = i % 3;
            l.position = Vec3(i, 1.0 / 3.0, 0.7);
            l.velocity = Vec3(0.001, -0.002, -0.5);
            l.age_s = 0.1;
            l.size = 0.05;
            l.albedo = Vec3f(0.2f, 0.4f, 0.1f);
            ts.leaves.push_back(l);
        }
        s.trees.push_back(ts);
        d.frames.push_back(s);
    }
    return d;
}

TEST(Cache, BinaryRoundTripIsExact) {
    const CacheData d = sample();
    const std::string bytes = encode_cache(d);
    const CacheData r = decode_cache(bytes, "x.cache");
    EXPECT_EQ(encode_cache(r), bytes);
    ASSERT_EQ(r.frames.size(), 3u);
    EXPECT_EQ(r.frames[2].trees[0].leaves[1].position, d.frames[2].trees[0].leaves[1].position);
    EXPECT_EQ(r.trees[0].name, "happy");
    EXPECT_EQ(r.frames[1].trees[0].particles[1], d.frames[1].trees[0].particles[1]);
}

TEST(Cache, BrokenFilesAreNamedErrors) {
    const std::string bytes = encode_cache(sample());
    auto error = [](const std::string& b) {
        try {
            decode_cache(b, "bad.cache");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error(bytes.substr(0, bytes.size() - 20)).find("bad.cache"), std::string::npos);
    EXPECT_NE(error("hello world, not a cache").find("not an iamatree cache"), std::string::npos);
    std::string v1 = bytes;  // the format before the animation hash
    v1[8] = 1;
    EXPECT_NE(error(v1).find("version 1 is not supported"), std::string::npos) << error(v1);
    std::string flipped = bytes;
    flipped[100] ^= 1;
    EXPECT_NE(error(flipped).find("checksum"), std::string::npos);
    EXPECT_NE(error("{\"format\":1}").find("JSON"), std::string::npos);
}

TEST(Cache, FilesAndJson) {
    const auto dir = test::temp_dir();
    const std::string bin = (dir / "a.cache").string(), json = (dir / "a.json").string();
    write_cache_binary(sample(), bin);
    write_cache_json(sample(), json);
    EXPECT_EQ(encode_cache(read_cache(bin)), encode_cache(sample()));
    std::ifstream in(json);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"iamatree-cache\""), std::string::npos);
    EXPECT_NE(text.find("\"leaves\""), std::string::npos);
}

}  // namespace
}  // namespace iamatree::sim
