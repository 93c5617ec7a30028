// RecordRelease (sim/record_release.h) on hand-made records: what it frees is exactly what no
// frame in the read range [first, last] reads, so those frames rebuild the same leaves as from the
// untouched records; the others lose their tree states and dead births.
#include "sim/record_release.h"

#include <gtest/gtest.h>

#include "sim/frame_compare.h"

namespace iamatree::sim {
namespace {

// Frame f (step 10 f) has one tree and f + 1 births, the k-th living 5 + 7 k steps.
std::vector<FrameRecord> make_records(int frames) {
    std::vector<FrameRecord> records;
    LiveWindow window;
    for (int f = 0; f < frames; ++f) {
        FrameRecord r;
        r.frame = f;
        r.step = 10 * f;
        r.time_s = 0.05 * f;
        r.trees.resize(1);
        r.trees[0].particles[kTip0] = Vec3(0.1 * f, 0.0, 1.0);
        r.shutter.push_back({r.time_s, r.trees});
        r.births.resize(1);
        for (int k = 0; k <= f; ++k) {
            LeafBirth b;
            b.born.id = leaf_id(0, 0, static_cast<std::uint64_t>(100 * f + k));
            b.born.position = Vec3(f, k, 2.0);
            b.born.velocity = Vec3(0.0, 0.0, -0.1);
            b.born.size = 0.05;
            b.birth_step = r.step - 3;
            b.death_step = r.step + 5 + 7 * k;
            r.births[0].push_back(b);
        }
        r.first_live_frame = window.add(r);
        records.push_back(std::move(r));
    }
    return records;
}

TEST(RecordRelease, FreesOnlyWhatTheReadFramesDoNotRead) {
    const int frames = 60, first = 15, last = 25;
    const std::vector<FrameRecord> untouched = make_records(frames);
    std::vector<FrameRecord> records;
    RecordRelease release(first, last);
    for (const FrameRecord& r : untouched) {
        records.push_back(r);
        release.after_frame(records);
    }
    const double dt = 1.0 / 200.0;
    for (int f = first; f <= last; ++f) {
        const FrameState a = state_from_records(untouched, f, dt);
        expect_identical(a, state_from_records(records, f, dt));
        EXPECT_FALSE(records[static_cast<std::size_t>(f)].shutter.empty());
    }
    EXPECT_GT(state_from_records(untouched, first, dt).trees[0].leaves.size(), 3u);
    for (int g = 0; g < frames; ++g) {
        const bool read = first <= g && g <= last;
        EXPECT_EQ(records[static_cast<std::size_t>(g)].trees.empty(), !read) << g;
        EXPECT_EQ(records[static_cast<std::size_t>(g)].shutter.empty(), !read) << g;
    }
    // Births: those dead by the first read frame, and those after the last read frame that are
    // dead by the last simulated one.
    const std::uint32_t dead_before = untouched[first].first_live_frame;
    const std::uint32_t dead_at_end = untouched.back().first_live_frame;
    ASSERT_GT(dead_before, 0u);
    ASSERT_GT(dead_at_end, static_cast<std::uint32_t>(last + 1));
    std::size_t freed = 0;
    for (std::uint32_t g = 0; g < untouched.size(); ++g) {
        const bool dead =
            g < dead_before || (g > static_cast<std::uint32_t>(last) && g < dead_at_end);
        EXPECT_EQ(records[g].births[0].empty(), dead) << g;
        if (dead) freed += untouched[g].births[0].size();
    }
    EXPECT_EQ(release.births_released(), freed);
}

}  // namespace
}  // namespace iamatree::sim
