#pragma once
// The mapped parameters of a tree, declared once. Each row of IAT_CONTROL_FIELDS is
//   X(member, Enumerator, Type, neutral value, Domain, what it drives)
// and everything that lists parameters is generated from it: the `Parameter` enum and its
// TOML names (mapping files' `parameter = "…"`), the ControlSample members and their neutral
// values, lerp, the assignment of a mapping row's value, the domain check of a row's range,
// the simulation cache's binary field list and its JSON keys (sim/cache.cpp). Adding a mapped
// parameter is one row here plus its use in the simulation (docs/ARCHITECTURE.md "How to").
//
// Row order is the binary cache's field order: append new rows at the end, or bump the
// cache format version (docs/CACHE.md).
#include <span>
#include <type_traits>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree::mapping {

// What values a row's output range may take.
enum class Domain { Any, Positive, NonNegative, Fraction };

// clang-format off
#define IAT_CONTROL_FIELDS(X)                                                                      \
    X(center_offset,     CenterOffset,    Vec3,   Vec3(0.0), Domain::Any,                          \
      "[m] added to the centre particle's rest position (vector row: _x, _y, _z columns)")         \
    X(rest_length_scale, RestLengthScale, double, 1.0,       Domain::Positive,                     \
      "L = L0 * scale, all 9 springs")                                                              \
    X(spring_factor,     SpringFactor,    double, 0.02,      Domain::NonNegative,                  \
      "f: ks = kd = 1e-3 * f (paper units, sim/lattice.h)")                                        \
    X(m1_z,              M1Z,             double, -1.0,      Domain::Any,                          \
      "m1.z of every branch spline (paper: m1 initially (0, 0, -1))")                              \
    X(leaf_rate,         LeafRate,        double, 0.0,       Domain::Fraction,                     \
      "fraction of leaves.rate_max (particles/s per emitter)")                                     \
    X(leaf_vz,           LeafVz,          double, -1.0,      Domain::Any,                          \
      "v.z at birth [paper velocity units] (paper: unit velocity (0, 0, -1))")                     \
    X(leaf_spread,       LeafSpread,      double, 0.0,       Domain::NonNegative,                  \
      "v.x, v.y uniform in [-spread, spread] at birth [paper velocity units]")                     \
    X(leaf_hue,          LeafHue,         double, 0.5,       Domain::Fraction,                     \
      "hue control in [0, 1] (the palette maps it to a Munsell hue)")                              \
    X(leaf_value,        LeafValue,       double, 0.5,       Domain::Fraction,                     \
      "value control in [0, 1] (the palette maps it to a Munsell value)")
// clang-format on

// What a mapping row drives. Each parameter is driven by at most one row; an unmapped
// parameter keeps its neutral value.
enum class Parameter {
#define IAT_X(member, Enumerator, Type, neutral, domain, doc) Enumerator,
    IAT_CONTROL_FIELDS(IAT_X)
#undef IAT_X
};

inline constexpr EnumName<Parameter> kParameterNames[] = {
#define IAT_X(member, Enumerator, Type, neutral, domain, doc) {Parameter::Enumerator, #member},
    IAT_CONTROL_FIELDS(IAT_X)
#undef IAT_X
};
constexpr std::span<const EnumName<Parameter>> enum_names(Parameter) { return kParameterNames; }

// The physical parameters at one analysis frame. Neutral values are what an unmapped parameter
// keeps (and the "no input" state).
struct ControlSample {
#define IAT_X(member, Enumerator, Type, neutral, domain, doc) Type member = neutral;
    IAT_CONTROL_FIELDS(IAT_X)
#undef IAT_X
};

// Calls f(Parameter, pointer-to-member) for every field, in declaration order.
template <class F>
constexpr void for_each_control_field(F&& f) {
#define IAT_X(member, Enumerator, Type, neutral, domain, doc) \
    f(Parameter::Enumerator, &ControlSample::member);
    IAT_CONTROL_FIELDS(IAT_X)
#undef IAT_X
}

constexpr Domain parameter_domain(Parameter p) {
    switch (p) {
#define IAT_X(member, Enumerator, Type, neutral, domain, doc) \
    case Parameter::Enumerator:                               \
        return domain;
        IAT_CONTROL_FIELDS(IAT_X)
#undef IAT_X
    }
    return Domain::Any;
}

// 3 for a vector parameter (driven by a descriptor's _x, _y, _z columns), else 1.
constexpr int parameter_components(Parameter p) {
    int n = 1;
    for_each_control_field([&](Parameter q, auto member) {
        using T = std::remove_cvref_t<decltype(ControlSample{}.*member)>;
        if (q == p) n = std::is_same_v<T, Vec3> ? 3 : 1;
    });
    return n;
}

}  // namespace iamatree::mapping
