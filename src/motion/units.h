#pragma once
// Length units and up axes of input files, and their conversion to the project frame
// (right-handed, Z up, metres).
#include <span>
#include <string>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree::motion {

// What a user may name with --units.
// cmu: the CMU mocap database's BVH unit (inches / 0.45 = 5.644 cm), BVH only.
enum class LengthUnit { Mm, Cm, M, In, Cmu };
inline constexpr EnumName<LengthUnit> kLengthUnitNames[] = {{LengthUnit::Mm, "mm"},
                                                            {LengthUnit::Cm, "cm"},
                                                            {LengthUnit::M, "m"},
                                                            {LengthUnit::In, "in"},
                                                            {LengthUnit::Cmu, "cmu"}};
constexpr std::span<const EnumName<LengthUnit>> enum_names(LengthUnit) { return kLengthUnitNames; }

// The file's up axis, for --up-axis / `up_axis`.
enum class UpAxis { X, Y, Z };
inline constexpr EnumName<UpAxis> kUpAxisNames[] = {
    {UpAxis::X, "x"}, {UpAxis::Y, "y"}, {UpAxis::Z, "z"}};
constexpr std::span<const EnumName<UpAxis>> enum_names(UpAxis) { return kUpAxisNames; }

// Metres per unit for "m", "cm", "mm", "in", "cmu" (CMU mocap: inches / 0.45 = 5.644 cm); any
// other name is an input error naming `context`.
double metres_per_unit(const std::string& unit, const std::string& context);

// The unit that makes a raw standing height most human (closest to 1.7 m in log scale):
// "m", "cm", "mm", "in" or "cmu". Raw heights <= 0 give "cm".
std::string infer_units_from_stature(double raw_stature);

// Rotation from a file frame with the given up axis to Z up (all proper rotations):
//   "y": (x, y, z) -> (x, -z, y)   (BVH: Y up, actor facing +Z -> facing -Y, left stays +X)
//   "z": identity
//   "x": (x, y, z) -> (y, z, x)
// Any other axis is an input error naming `context`.
struct AxisMap {
    char up = 'y';
    Vec3 apply(const Vec3& v) const {
        switch (up) {
            case 'z':
                return v;
            case 'x':
                return Vec3(v.y, v.z, v.x);
            default:
                return Vec3(v.x, -v.z, v.y);
        }
    }
};
AxisMap axis_map(const std::string& up_axis, const std::string& context);

}  // namespace iamatree::motion
