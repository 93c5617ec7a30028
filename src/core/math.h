#pragma once
// Math aliases over GLM, so precision can change in one place. Simulation and analysis run in
// double (Vec3); render-side geometry is float (Vec3f).
#include <glm/glm.hpp>

namespace iamatree {
using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;
using Vec2f = glm::vec2;
using Vec3f = glm::vec3;
using Vec4f = glm::vec4;
using Mat4f = glm::mat4;

inline constexpr double kPi = 3.14159265358979323846;
}  // namespace iamatree
