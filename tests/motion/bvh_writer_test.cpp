#include "motion/bvh_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

using C = BvhChannel;

BvhDocument two_joint_doc() {
    BvhDocument doc;
    doc.joints.push_back(
        {"Hips",
         -1,
         Vec3{0, 90, 0},
         {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation},
         std::nullopt});
    doc.joints.push_back(
        {"Spine", 0, Vec3{0, 10.5, -1}, {C::Zrotation, C::Xrotation, C::Yrotation}, Vec3{0, 5, 0}});
    doc.frame_time_s = 0.005;
    doc.frame_count = 2;
    doc.values = {0, 90, 0, 1.23456, -0.00001, 2, 0.5, 100, -3.25, 0, 90.5, 0, 0, 0, 0, -1, -2, -3};
    return doc;
}

TEST(BvhWriter, FormatsHierarchyAndMotionExactly) {
    const std::string text = format_bvh(two_joint_doc());
    const std::string expected =
        "HIERARCHY\n"
        "ROOT Hips\n"
        "{\n"
        "  OFFSET 0 90 0\n"
        "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "  JOINT Spine\n"
        "  {\n"
        "    OFFSET 0 10.5 -1\n"
        "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "    End Site\n"
        "    {\n"
        "      OFFSET 0 5 0\n"
        "    }\n"
        "  }\n"
        "}\n"
        "MOTION\n"
        "Frames: 2\n"
        "Frame Time: 0.005\n"
        "0 90 0 1.2346 0 2 0.5 100 -3.25\n"
        "0 90.5 0 0 0 0 -1 -2 -3\n";
    EXPECT_EQ(text, expected);
}

TEST(BvhWriter, NestsSiblingsAndClosesEveryBrace) {
    BvhDocument doc;
    const std::vector<C> rot{C::Zrotation, C::Xrotation, C::Yrotation};
    doc.joints = {{"Root", -1, Vec3{0}, rot, std::nullopt},
                  {"A", 0, Vec3{1, 0, 0}, rot, Vec3{1, 0, 0}},
                  {"B", 0, Vec3{-1, 0, 0}, rot, std::nullopt},
                  {"B1", 2, Vec3{0, -1, 0}, rot, Vec3{0, -1, 0}}};
    doc.frame_time_s = 1.0 / 30.0;
    doc.frame_count = 1;
    doc.values.assign(12, 0.0);
    const std::string text = format_bvh(doc, 3);
    EXPECT_EQ(std::count(text.begin(), text.end(), '{'), std::count(text.begin(), text.end(), '}'));
    EXPECT_NE(text.find("  JOINT B\n  {\n"), std::string::npos);
    EXPECT_NE(text.find("    JOINT B1\n"), std::string::npos);
    EXPECT_NE(text.find("Frame Time: 0.03333333333333333\n"), std::string::npos);
}

TEST(BvhWriter, RejectsInconsistentDocuments) {
    BvhDocument doc = two_joint_doc();
    doc.values.pop_back();
    EXPECT_THROW(format_bvh(doc), Error);

    doc = two_joint_doc();
    doc.values[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(format_bvh(doc), Error);

    doc = two_joint_doc();
    doc.joints[1].parent = 1;  // not pre-order
    EXPECT_THROW(format_bvh(doc), Error);

    doc = two_joint_doc();
    doc.frame_time_s = 0.0;
    EXPECT_THROW(format_bvh(doc), Error);
}

TEST(BvhWriter, WritesAtomically) {
    const auto path = test::temp_dir() / "sub" / "out.bvh";
    write_bvh(path, two_joint_doc());
    EXPECT_EQ(read_file(path), format_bvh(two_joint_doc()));
    // A failing write leaves the previous file untouched.
    BvhDocument bad = two_joint_doc();
    bad.values.clear();
    EXPECT_THROW(write_bvh(path, bad), Error);
    EXPECT_EQ(read_file(path), format_bvh(two_joint_doc()));
}

}  // namespace
}  // namespace iamatree::motion
