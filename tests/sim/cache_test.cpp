// Cache version 3: records from a real LeafSystem run round-trip exactly (tree states and
// rebuilt leaves), a frame is read by seeking (only its record and its births window), and
// broken, old or foreign files are named errors.
#include "sim/cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "sim/frame_compare.h"
#include "support/test_support.h"

namespace iamatree::sim {
namespace {

constexpr double kRate = 200.0;

CacheHeader header() {
    CacheHeader d;
    d.fps = 25.0;
    d.rate_hz = kRate;
    d.animation_hash = "0123456789abcdef";
    TreeInfo t;
    t.name = "happy";
    t.trunk_p1 = Vec3(0, 0, 1.2);
    t.branch_radius_base = {0.03, 0.031, 0.032};
    t.branch_radius_tip = {0.01, 0.011, 0.012};
    d.trees = {t, t};
    d.trees[1].name = "sad";
    return d;
}

// One step of emission under controls that vary with the step.
void emit(LeafSystem& l, std::int64_t step) {
    mapping::ControlSample c;
    c.leaf_rate = 0.5 + 0.5 * std::sin(0.01 * static_cast<double>(step));
    c.leaf_vz = -1.0;
    c.leaf_spread = 0.01;
    c.leaf_hue = 0.25;
    l.emit(step, c, 0.5, {Vec3(0.5, 0, 1.3), Vec3(0, 0.5, 1.3), Vec3(-0.5, 0, 1.3)});
}

LeafParams short_lived() {
    LeafParams p;
    p.rate_max = 300.0;
    p.lifetime_s = 0.4;
    return p;
}

// `frames` frames of two trees whose leaves come from real LeafSystems (8 steps a frame), with
// short lifetimes so the live window moves on.
std::vector<FrameRecord> records(int frames) {
    std::vector<LeafSystem> leaves = {LeafSystem(short_lived(), 5, 0, 1.0 / kRate),
                                      LeafSystem(short_lived(), 5, 1, 1.0 / kRate)};
    std::vector<FrameRecord> out;
    LiveWindow window;
    std::int64_t step = 0;
    for (int f = 0; f < frames; ++f) {
        FrameRecord r;
        r.frame = f;
        for (; step < 8 * f;) {
            ++step;
            for (LeafSystem& l : leaves) emit(l, step);
        }
        r.step = step;
        r.time_s = static_cast<double>(step) / kRate;
        for (std::size_t t = 0; t < leaves.size(); ++t) {
            TreeState ts;
            ts.particles[1] = Vec3(0.1 * f, 0.2 + static_cast<double>(t), 1.3);
            ts.splines[2].m1 = Vec3(0, 0, -1.25 - f);
            ts.controls.leaf_rate = 0.3;
            r.trees.push_back(ts);
            std::vector<LeafBirth> born = leaves[t].take_births();
            for (LeafBirth& b : born) b.born.albedo = Vec3f(0.2f, 0.4f * float(t), 0.1f);
            r.births.push_back(std::move(born));
        }
        r.first_live_frame = window.add(r);
        out.push_back(std::move(r));
    }
    return out;
}

std::string write_file(const std::vector<FrameRecord>& recs, const std::string& name) {
    const std::string path = (test::temp_dir() / name).string();
    write_cache_binary(header(), recs, path);
    return path;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Cache, RoundTripGivesTheSameStatesAndLeaves) {
    const auto recs = records(60);
    const MemoryFrames memory(recs, kRate);
    const auto reader = CacheReader::open(write_file(recs, "a.cache"));
    ASSERT_EQ(reader->frame_count(), 60);
    EXPECT_EQ(reader->header().trees[1].name, "sad");
    EXPECT_EQ(reader->header().animation_hash, "0123456789abcdef");
    std::size_t leaves = 0;
    for (int f = 0; f < 60; ++f) {
        const FrameState a = memory.state(f), b = reader->state(f);
        expect_identical(a, b);
        leaves += a.trees[0].leaves.size();
    }
    EXPECT_GT(leaves, 1000u);
    EXPECT_GT(recs.back().first_live_frame, 40u) << "lifetime 0.4 s = 10 frames back";
}

TEST(Cache, RebuiltLeavesAreTheSimulationsSnapshot) {
    // The same LeafSystems stepped again, compared with their own snapshot at every frame.
    const auto recs = records(40);
    const MemoryFrames memory(recs, kRate);
    LeafSystem l(short_lived(), 5, 1, 1.0 / kRate);
    std::int64_t step = 0;
    for (int f = 0; f < 40; ++f) {
        for (; step < 8 * f;) emit(l, ++step);
        std::vector<LeafState> expected = l.snapshot(step);
        for (LeafState& s : expected) s.albedo = Vec3f(0.2f, 0.4f, 0.1f);
        const auto got = memory.state(f).trees[1].leaves;
        ASSERT_EQ(got.size(), expected.size()) << f;
        for (std::size_t i = 0; i < got.size(); ++i) expect_identical(got[i], expected[i]);
    }
}

TEST(Cache, OneFrameReadsItsRecordAndItsBirthsOnly) {
    const auto recs = records(400);
    const std::string path = write_file(recs, "long.cache");
    const auto size = std::filesystem::file_size(path);
    const auto reader = CacheReader::open(path);
    const std::uint64_t opened = reader->bytes_read();
    EXPECT_LT(opened, size / 10) << "open reads the header and index only";
    const FrameState f = reader->state(300);
    const std::uint64_t frame = reader->bytes_read() - opened;
    EXPECT_LT(frame, size / 20) << "a lifetime of 0.4 s is 10 of 400 frames";
    expect_identical(f, MemoryFrames(recs, kRate).state(300));
}

std::string error_of(const std::string& bytes, int frame = -1) {
    const std::string path = (test::temp_dir() / "bad.cache").string();
    std::ofstream(path, std::ios::binary) << bytes;
    try {
        const auto r = CacheReader::open(path);
        if (frame >= 0) r->state(frame);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(Cache, BrokenOldAndForeignFilesAreNamedErrors) {
    const std::string bytes = slurp(write_file(records(20), "good.cache"));
    EXPECT_EQ(error_of(bytes, 19), "");
    const std::string truncated = error_of(bytes.substr(0, bytes.size() - 20));
    EXPECT_NE(truncated.find("bad.cache"), std::string::npos) << truncated;
    EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
    EXPECT_NE(error_of("hello world, not a cache").find("not an iamatree cache"),
              std::string::npos);
    for (char v : {1, 2}) {
        std::string old = bytes;
        old[8] = v;
        const std::string e = error_of(old);
        EXPECT_NE(e.find("version " + std::to_string(v) + " is not supported"), std::string::npos)
            << e;
        EXPECT_NE(e.find("re-run 'iamatree simulate"), std::string::npos) << e;
    }
    std::string header = bytes;
    header[20] ^= 1;  // inside rate_hz
    EXPECT_NE(error_of(header).find("checksum"), std::string::npos);
    // A flipped byte in the last frame's record: open passes, reading that frame does not.
    std::string record = bytes;
    record[bytes.size() - 32 - 20 * 40 - 10] ^= 1;
    EXPECT_EQ(error_of(record), "");
    const std::string e = error_of(record, 19);
    EXPECT_NE(e.find("checksum mismatch in frame 19"), std::string::npos) << e;
    EXPECT_NE(error_of("{\"format\":1}").find("JSON"), std::string::npos);
}

TEST(Cache, JsonListsEveryFramesLiveLeaves) {
    const auto recs = records(12);
    const std::string json = (test::temp_dir() / "a.json").string();
    write_cache_json(header(), MemoryFrames(recs, kRate), json);
    const std::string text = slurp(json);
    EXPECT_NE(text.find("\"iamatree-cache\""), std::string::npos);
    EXPECT_NE(text.find("\"leaves\""), std::string::npos);
    EXPECT_NE(text.find("\"version\": 3"), std::string::npos);
}

TEST(Cache, SizeBoundCoversTheFile) {
    const auto recs = records(50);
    std::uint64_t births = 0;
    for (const auto& r : recs)
        for (const auto& t : r.births) births += t.size();
    const auto size = std::filesystem::file_size(write_file(recs, "b.cache"));
    EXPECT_LE(size, cache_size_bound(2, 50, births));
    EXPECT_GT(size, cache_size_bound(2, 50, births) - 2 * 3 * 4100 - 4200);  // strings at most
}

}  // namespace
}  // namespace iamatree::sim
