// Study files, stimuli, the Williams design and the orders.
#include "study/design.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/error.h"
#include "study/study_file.h"
#include "study/study_fixture.h"

namespace iamatree::study {
namespace {

using test::kPathOnly;
using test::kRasterAndPath;

Study parse_in_temp(const std::string& toml) {
    const auto dir = iamatree::test::temp_dir();
    return load_study(test::write_study(dir, toml));
}

std::string error_of(const std::string& toml) {
    try {
        parse_in_temp(toml);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    return "";
}

TEST(StudyFile, ReadsTheFixture) {
    const Study s = parse_in_temp(test::study_toml(4, kRasterAndPath));
    EXPECT_EQ(s.participants, 4);
    ASSERT_EQ(s.motions.size(), 2u);
    EXPECT_EQ(s.motions[1].emotion, "sad");
    ASSERT_EQ(s.chunks.size(), 3u);
    EXPECT_EQ(s.chunks[2].start_s, 2.0);
    ASSERT_EQ(s.conditions.size(), 2u);
    EXPECT_EQ(s.conditions[0].renderer, "raster");
    EXPECT_EQ(s.conditions[1].renderer, "path");
    ASSERT_EQ(s.likert.size(), 2u);
    EXPECT_EQ(s.likert[0].id, "valence");
    EXPECT_EQ(s.likert[0].max, 7);
    EXPECT_EQ(s.adjectives.size(), 9u);
    EXPECT_EQ(s.adjectives[2], "Very Happy");
}

TEST(StudyFile, StrictErrorsWithFileAndLine) {
    // Unknown top-level key: line 4 of the file.
    const std::string unknown = error_of(test::study_toml(1, kPathOnly, "partcipants = 3"));
    EXPECT_NE(unknown.find("study.toml:4"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("partcipants"), std::string::npos) << unknown;
    // Unknown key in a [[chunk]].
    std::string t = test::study_toml(1, kPathOnly);
    t += "[[chunk]]\nname = \"d\"\nstart_s = 3\nend_s = 4\nduration = 1\n";
    EXPECT_NE(error_of(t).find("duration"), std::string::npos);
    // Chunk ending before it starts; unknown condition; duplicate emotion; missing motion file.
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly) +
                       "[[chunk]]\nname = \"d\"\nstart_s = 4\nend_s = 3\n")
                  .find("end_s"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, "[[condition]]\nname = \"video\"\n"))
                  .find("expected one of: character, raster, path"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly) +
                       "[[motion]]\nemotion = \"happy\"\nmotion = \"happy.bvh\"\n")
                  .find("listed twice"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly) +
                       "[[motion]]\nemotion = \"cool\"\nmotion = \"missing.bvh\"\n")
                  .find("no such file"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, "[[condition]]\nname = \"character\"\n"))
                  .find("[[performer]]"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly) +
                       "[ratings]\nvalence = { min = 1, max = 7, colour = 2 }\n")
                  .find("colour"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly,
                                        "[[ratings.group]]\nname = \"Joy\"\n"
                                        "adjectives = [\"Happy\", \"Joyful\"]\n"))
                  .find("'Joyful' is not one of [ratings] adjectives"),
              std::string::npos);
    EXPECT_NE(error_of(test::study_toml(1, kPathOnly) +
                       "[practice]\nemotion = \"cool\"\nchunk = \"a\"\ncondition = \"path\"\n")
                  .find("not an emotion"),
              std::string::npos);
}

TEST(Williams, EvenAndOddSquaresAreBalanced) {
    for (int n : {1, 2, 3, 4, 5, 6, 7, 30}) {
        const auto rows = williams_square(n);
        ASSERT_EQ(static_cast<int>(rows.size()), n % 2 == 0 ? n : 2 * n);
        std::map<std::pair<int, int>, int> pairs;
        std::vector<std::map<int, int>> in_column(static_cast<std::size_t>(n));
        for (const auto& row : rows) {
            ASSERT_EQ(std::set<int>(row.begin(), row.end()).size(), static_cast<std::size_t>(n));
            for (int k = 0; k < n; ++k) ++in_column[k][row[k]];
            for (int k = 0; k + 1 < n; ++k) ++pairs[{row[k], row[k + 1]}];
        }
        // Every treatment equally often in every position...
        for (const auto& col : in_column)
            for (const auto& [t, c] : col) EXPECT_EQ(c, static_cast<int>(rows.size()) / n);
        // ...and every ordered pair of distinct treatments follows equally often (first-order
        // carry-over balance): once for even n, twice for odd n over the 2n rows.
        if (n > 1) {
            EXPECT_EQ(pairs.size(), static_cast<std::size_t>(n * (n - 1))) << n;
            for (const auto& [p, c] : pairs) EXPECT_EQ(c, n % 2 == 0 ? 1 : 2) << n;
        }
    }
}

TEST(Orders, AutoPicksWilliamsWhenTheCountAllows) {
    std::string name;
    const auto w = participant_orders(6, 12, 3, OrderDesign::Auto, name);
    EXPECT_EQ(name, "williams");
    std::map<std::pair<int, int>, int> pairs;
    for (const auto& o : w)
        for (std::size_t k = 0; k + 1 < o.size(); ++k) ++pairs[{o[k], o[k + 1]}];
    for (const auto& [p, c] : pairs) EXPECT_EQ(c, 2);  // two complete squares
    const auto s = participant_orders(6, 7, 3, OrderDesign::Auto, name);
    EXPECT_EQ(name, "shuffle");
    for (const auto& o : s) EXPECT_EQ(std::set<int>(o.begin(), o.end()).size(), 6u);
    EXPECT_NE(s[0], s[1]);
    // Deterministic in the seed, different across seeds.
    EXPECT_EQ(participant_orders(6, 7, 3, OrderDesign::Auto, name), s);
    EXPECT_NE(participant_orders(6, 7, 4, OrderDesign::Auto, name), s);
    EXPECT_THROW(participant_orders(6, 7, 3, OrderDesign::Williams, name), Error);
}

TEST(Design, StimuliIdsHashesAndBlindedView) {
    const auto dir = iamatree::test::temp_dir();
    const Study s = load_study(test::write_study(
        dir, test::study_toml(2, kRasterAndPath, "") +
                 "[practice]\nemotion = \"sad\"\nchunk = \"b\"\ncondition = \"path\"\n"));
    const Design d = make_design(s, "v1");
    ASSERT_EQ(d.stimuli.size(), 12u);
    EXPECT_EQ(d.stimuli[0].id, "s01");
    EXPECT_EQ(d.stimuli[0].file, "clips/s01.mp4");
    EXPECT_EQ(d.stimuli[0].emotion, "happy");
    EXPECT_EQ(d.stimuli[0].condition, "raster");
    EXPECT_EQ(d.stimuli[3].chunk, "b");
    EXPECT_EQ(d.stimuli[3].first_frame, 10);  // 1 s at 10 fps
    EXPECT_EQ(d.stimuli[3].last_frame, 19);
    ASSERT_TRUE(d.practice);
    EXPECT_EQ(d.find_stimulus(*d.practice)->emotion, "sad");
    std::set<std::string> hashes;
    for (const Stimulus& st : d.stimuli) hashes.insert(st.hash);
    EXPECT_EQ(hashes.size(), 12u);
    // A new build, or new motion bytes, changes the hashes.
    EXPECT_NE(make_design(s, "v2").stimuli[0].hash, d.stimuli[0].hash);
    std::ofstream(dir / "happy.bvh") << "changed";
    EXPECT_NE(make_design(s, "v1").stimuli[0].hash, d.stimuli[0].hash);
    EXPECT_EQ(make_design(s, "v1").stimuli[6].hash, d.stimuli[6].hash);  // sad: unchanged
    // The page's view names no emotion, chunk or condition.
    const std::string pub = public_json(d).dump();
    for (const char* word : {"happy", "sad", "raster", "\"a\"", "chunk", "condition"})
        EXPECT_EQ(pub.find(word), std::string::npos) << word;
    EXPECT_EQ(d.participants, (std::vector<std::string>{"P01", "P02"}));
}

TEST(Design, ManifestRoundTripsThroughTheFolder) {
    const auto dir = test::make_study_dir(test::study_toml(3, kPathOnly));
    const Design d = load_design(dir);
    EXPECT_EQ(d.stimuli.size(), 6u);
    EXPECT_EQ(d.orders.size(), 3u);
    EXPECT_FALSE(d.clips_rendered);
    for (const char* f : {"index.html", "study.js", "study.css", "study.json", "orders.json"})
        EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
    EXPECT_EQ(d.order_design, "shuffle");  // 3 is not a multiple of 6
}

}  // namespace
}  // namespace iamatree::study
