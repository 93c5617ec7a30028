// BVH grammar: hierarchy, channels, MOTION header, and every malformed-input error path.
#include "motion/bvh_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "bvh_test_util.h"
#include "core/error.h"

namespace iamatree::motion {
namespace {

std::string error_of(const std::string& text) {
    try {
        parse_bvh(text, "t.bvh");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    return "";
}

TEST(BvhReader, ParsesHierarchyChannelsAndFrames) {
    const BvhFile b = parse_bvh(testing::humanoid_bvh(3), "h.bvh");
    EXPECT_EQ(b.channel_count, 66);
    EXPECT_EQ(b.frame_count, 3);
    EXPECT_DOUBLE_EQ(b.frame_time_s, 0.0333333);
    ASSERT_EQ(b.values.size(), 3u * 66u);
    EXPECT_EQ(b.joints[0].name, "Hips");
    EXPECT_EQ(b.joints[0].parent, -1);
    EXPECT_EQ(b.joints[1].name, "LeftUpLeg");
    EXPECT_EQ(b.joints[1].first_channel, 6);
    EXPECT_EQ(b.joints[1].channels[0], BvhChannel::Zrotation);
    EXPECT_EQ(b.joints[5].name, "LeftToeBase_end");
    EXPECT_TRUE(b.joints[5].end_site);
    EXPECT_EQ(b.joints[5].offset, Vec3(0, 0, 5));
    EXPECT_DOUBLE_EQ(b.value(2, 0), 1.0);
}

TEST(BvhReader, AcceptsCrlfTabsTrailingSpacesAndSplitColons) {
    std::string t = testing::humanoid_bvh(2, " \r\n");
    const BvhFile b = parse_bvh(t, "crlf.bvh");
    EXPECT_EQ(b.frame_count, 2);
    std::string s =
        "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n End site\n {\n OFFSET 1 0 "
        "0\n }\n}\n"
        "MOTION\nFrames : 2\nFrame Time : 0.01\n+1.5\n\n-2e1\n";
    const BvhFile c = parse_bvh(s, "s.bvh");
    EXPECT_EQ(c.frame_count, 2);
    EXPECT_DOUBLE_EQ(c.value(1, 0), -20.0);
}

TEST(BvhReader, SeveralRootsAreAForest) {
    std::string s =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nROOT B\n{\nOFFSET 1 0 0\n"
        "CHANNELS 2 Yposition Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n";
    const BvhFile b = parse_bvh(s, "f.bvh");
    ASSERT_EQ(b.joints.size(), 2u);
    EXPECT_EQ(b.joints[1].parent, -1);
    EXPECT_EQ(b.joints[1].first_channel, 1);
}

TEST(BvhReader, MalformedInputsNameFileAndLine) {
    const std::string good = testing::humanoid_bvh(2);
    struct Case {
        std::string text, needle;
    };
    const std::string head =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\n";
    const Case cases[] = {
        {"", "empty file"},
        {"   \n\t\n", "empty file"},
        {"garbage\x01\x02", "expected HIERARCHY"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0", "t.bvh:4: unexpected end of file"},
        {good.substr(0, good.size() / 2), "t.bvh:"},
        {head + "Frames: 2\nFrame Time: 0.1\n1 2 3\n", "'Frames: 2' but the file has 1"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n", "more frame lines"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 2\n",
         "t.bvh:10: frame line has 2 values, expected 3"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 nan 3\n", "not finite"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 inf 3\n", "not finite"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 1e400 3\n", "expected a number"},
        {head + "Frames: 1\nFrame Time: 0.1\n1 2 x3\n", "expected a number"},
        {head + "Frames: 99999999999999\nFrame Time: 0.1\n1 2 3\n",
         "'Frames: 99999999999999' but the file has 1"},
        {head + "Frames: -3\nFrame Time: 0.1\n", "non-negative integer"},
        {head + "Frames: 1\nFrame Time: 0\n1 2 3\n", "frame time must be"},
        {head + "Frames: 0\nFrame Time: 0.1\n", "no frames"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 7 Xrotation\n}\n", "integer 0..6"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Xrotation\n}\n", "listed twice"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\n", "unknown channel"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nBONE 3\n}\n", "t.bvh:5: unknown keyword 'BONE'"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nJOINT A\n{\nOFFSET 0 0 "
         "0\n}\n}\n",
         "duplicate joint name"},
        {"HIERARCHY\nMOTION\nFrames: 1\n", "expected ROOT"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n",
         "no CHANNELS"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nMOTION\n", "missing '}'"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n}\n",
         "expected ROOT or MOTION"},
        {"HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nEnd Site\n{\nOFFSET 0 0 0\nCHANNELS 1 "
         "Xrotation\n}\n}\n",
         "End Site cannot have CHANNELS"},
    };
    for (const Case& c : cases) {
        const std::string msg = error_of(c.text);
        EXPECT_NE(msg.find(c.needle), std::string::npos)
            << "text:\n"
            << c.text.substr(0, 200) << "\nmessage: " << msg;
    }
}

TEST(BvhReader, DeepNestingIsLimitedNotRecursive) {
    std::string s = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    for (int i = 1; i < 100000; ++i) s += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
    const std::string msg = error_of(s);
    EXPECT_NE(msg.find("nested deeper than"), std::string::npos) << msg;
}

TEST(BvhReader, AbsurdFramesDoesNotAllocateFromHeader) {
    // 2^31 declared frames with one data line: must fail on the count, not on allocation.
    const std::string s =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
        "Zrotation Xrotation Yrotation\n}\nMOTION\nFrames: 2147483648\nFrame Time: 0.1\n1 2 3 4 5 "
        "6\n";
    EXPECT_NE(error_of(s).find("but the file has 1"), std::string::npos);
}

}  // namespace
}  // namespace iamatree::motion
