#include "motion/marker_set.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::motion {
namespace {

TEST(MarkerSet, LabelPatterns) {
    EXPECT_TRUE(label_matches("LASI", "LASI"));
    EXPECT_TRUE(label_matches("lasi", "LASI"));
    EXPECT_TRUE(label_matches("LASI", "Subject01:LASI"));
    EXPECT_TRUE(label_matches("*:LASI", "Bob:lasi"));
    EXPECT_FALSE(label_matches("*:LASI", "LASI"));
    EXPECT_TRUE(label_matches("L?SI", "LASI"));
    EXPECT_TRUE(label_matches("L_*", "L_IAS"));
    EXPECT_FALSE(label_matches("LASI", "LASI2"));
    EXPECT_FALSE(label_matches("Bob:LASI", "Ann:LASI"));
}

TEST(MarkerSet, ShippedSetsParse) {
    const auto& sets = builtin_marker_sets();
    std::vector<std::string> names;
    for (const auto& s : sets) names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"helen-hayes", "plug-in-gait", "qualisys-pyomeca"}));
}

std::vector<std::string> plug_in_gait_labels(const std::string& prefix) {
    std::vector<std::string> l;
    for (const char* m :
         {"LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RBAK", "LSHO",
          "LUPA", "LELB", "LFRM", "LWRA", "LWRB", "LFIN", "RSHO", "RUPA", "RELB", "RFRM",
          "RWRA", "RWRB", "RFIN", "LASI", "RASI", "LPSI", "RPSI", "LTHI", "LKNE", "LTIB",
          "LANK", "LHEE", "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"})
        l.push_back(prefix + m);
    return l;
}

TEST(MarkerSet, AutoChoiceByLabels) {
    auto m = choose_marker_set(builtin_marker_sets(), plug_in_gait_labels("Subject:"));
    ASSERT_NE(m.set, nullptr);
    EXPECT_EQ(m.set->name, "plug-in-gait");
    EXPECT_TRUE(m.complete());

    // Lower body only: the best match is Helen Hayes, and the missing roles are named.
    std::vector<std::string> lower = {"SACR", "LASI", "RASI", "LTHI", "LKNE",
                                      "LTIB", "LANK", "LHEE", "LTOE", "RTHI",
                                      "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};
    m = choose_marker_set(builtin_marker_sets(), lower);
    ASSERT_NE(m.set, nullptr);
    EXPECT_EQ(m.set->name, "helen-hayes");
    EXPECT_FALSE(m.complete());
    EXPECT_EQ(role_list(m.missing_required),
              "neck, head, left_shoulder, right_shoulder, left_elbow, right_elbow, left_hand, "
              "right_hand");

    m = choose_marker_set(builtin_marker_sets(), {"RFT1", "RFT2", "PV1"});
    EXPECT_EQ(m.set, nullptr);
}

TEST(MarkerSet, AlternativesAndWeights) {
    auto doc = parse_toml_string(
        "name = \"t\"\n[roles]\npelvis = [\"LPSI|SACR\", \"LASI\"]\n"
        "head_top = { markers = [\"A\", \"B\"], weights = [1.5, -0.5] }\n",
        "t.toml");
    const MarkerSet s = parse_marker_set(doc, "t.toml");
    const auto m = match_marker_set(s, {"LASI", "SACR", "A", "B"});
    ASSERT_EQ(m.roles.size(), 2u);
    for (const auto& r : m.roles) {
        if (r.role == Role::Pelvis) {
            EXPECT_EQ(r.markers, (std::vector<int>{1, 0}));
            EXPECT_DOUBLE_EQ(r.weights[0], 0.5);
        } else {
            EXPECT_TRUE(r.affine);
            EXPECT_DOUBLE_EQ(r.weights[1], -0.5);
        }
    }
}

TEST(MarkerSet, BadFilesReportFileAndLine) {
    auto expect_error = [](const std::string& text, const std::string& needle) {
        try {
            parse_marker_set(parse_toml_string(text, "m.toml"), "m.toml");
            ADD_FAILURE() << "no error for " << text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("m.toml:"), std::string::npos) << e.what();
        }
    };
    expect_error("name = \"x\"\n[roles]\nleft_hnd = [\"A\"]\n", "unknown role");
    expect_error(
        "name = \"x\"\n[roles]\nhead = { markers = [\"A\", \"B\"], weights = [0.5, 0.6] }\n",
        "sum to");
    expect_error("name = \"x\"\n[roles]\nhead = { markers = [\"A\"], weights = [0.5, 0.5] }\n",
                 "weights for");
    expect_error("name = \"x\"\n[roles]\nhead = []\n", "no markers");
    expect_error("name = \"x\"\ncolour = 3\n[roles]\nhead = [\"A\"]\n", "colour");
}

}  // namespace
}  // namespace iamatree::motion
