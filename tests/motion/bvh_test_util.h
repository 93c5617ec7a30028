#pragma once
// Small hand-made BVH texts shared by the motion_bvh tests.
#include <string>

namespace iamatree::motion::testing {

// A minimal CMU-like humanoid: 3 channels below the root, ZXY root / ZYX elsewhere, in cm.
inline std::string humanoid_bvh(int frames = 2, const std::string& eol = "\n") {
    std::string s;
    auto line = [&](const std::string& l) { s += l + eol; };
    line("HIERARCHY");
    line("ROOT Hips");
    line("{");
    line("\tOFFSET 0 95 0");
    line("\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
    line("\tJOINT LeftUpLeg { OFFSET 9 -5 0");
    line("\t\tCHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\tJOINT LeftLeg { OFFSET 0 -42 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\tJOINT LeftFoot { OFFSET 0 -40 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\tJOINT LeftToeBase { OFFSET 0 -6 12 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\tEnd Site { OFFSET 0 0 5 } } } } }");
    line("\tJOINT RightUpLeg { OFFSET -9 -5 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\tJOINT RightLeg { OFFSET 0 -42 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\tJOINT RightFoot { OFFSET 0 -40 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\tJOINT RightToeBase { OFFSET 0 -6 12 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\tEnd Site { OFFSET 0 0 5 } } } } }");
    line("\tJOINT Spine { OFFSET 0 10 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\tJOINT Spine1 { OFFSET 0 20 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\tJOINT Neck { OFFSET 0 20 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\tJOINT Head { OFFSET 0 10 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\tEnd Site { OFFSET 0 18 0 } } }");
    line("\t\t\tJOINT LeftShoulder { OFFSET 3 15 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\tJOINT LeftArm { OFFSET 15 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\tJOINT LeftForeArm { OFFSET 28 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\t\tJOINT LeftHand { OFFSET 25 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\t\t\tEnd Site { OFFSET 8 0 0 } } } } }");
    line("\t\t\tJOINT RightShoulder { OFFSET -3 15 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\tJOINT RightArm { OFFSET -15 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\tJOINT RightForeArm { OFFSET -28 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\t\tJOINT RightHand { OFFSET -25 0 0 CHANNELS 3 Zrotation Yrotation Xrotation");
    line("\t\t\t\t\t\t\tEnd Site { OFFSET -8 0 0 } } } } }");
    line("\t\t}");
    line("\t}");
    line("}");
    line("MOTION");
    line("Frames: " + std::to_string(frames));
    line("Frame Time: 0.0333333");
    const int channels = 6 + 3 * 20;
    for (int f = 0; f < frames; ++f) {
        std::string l;
        for (int c = 0; c < channels; ++c) {
            double v = 0.0;
            if (c == 0) v = 0.5 * f;  // root x drifts
            if (c == 1) v = 95.0;     // root height
            if (c == 9) v = 2.0 * f;  // left hip bends a little
            l += std::to_string(v) + " ";
        }
        line(l);
    }
    return s;
}

}  // namespace iamatree::motion::testing
