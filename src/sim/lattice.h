#pragma once
// The mass-spring lattice of the paper (Figure 2): a reversed tetrahedron whose apex is fixed at
// the trunk top and whose base particles are the three branch tips, plus a centre particle (the
// tree's centre of mass) tied to the tips by three more springs. 9 linear damped springs, rest
// lengths = initial distances (x the breathing control), no gravity, RK4 at a fixed dt.
//
// Coordinates are relative to the apex (apex = origin), so "no input" is bit-exactly at rest.
//
// Units (docs/MAPPING.md "Flow and the paper's units"): the paper's ks = kd = 1e-3 * f has no
// units. We read it in the unit system (kg, m, tau) with tau = kTimeUnitS = 0.05 s:
//   ks [N/m]   = 1e-3 f / tau²        kd [N s/m] = 1e-3 f / tau
// and give each tip kTipMassKg = 0.25 g. Then a branch's natural period (tests/sim/lattice_test)
// is 0.37 s at f = 0.2 (F = 200 m/s³), 1.05 s at f = 0.025 and 3.0 s at f = 0.003, damping ratio
// ~0.05-0.4, and omega * dt < 0.15 (dt = 5 ms) at the mapping's hard limit f = 0.5: RK4 (stable
// to ~2.8) has a wide margin.
#include <array>
#include <string>

#include "core/math.h"
#include "sim/frame_state.h"

namespace iamatree::sim {

inline constexpr double kTipMassKg = 2.5e-4;
inline constexpr double kTimeUnitS = 0.05;
inline constexpr double kBaseStiffness = 1e-3;  // the paper's 10^-3 (per unit of f)
inline constexpr double kBaseDamping = 1e-3;    // the paper's 10^-3 (per unit of f)
// Branch elasticity: each tip is also pulled towards its rest position (apex-relative, x the
// breathing scale) with kAnchor * ks and kAnchor * kd. The paper's 9 springs alone leave a
// zero-stiffness mechanism (the tip triangle twisting about the apex-centre axis: every spring
// is perpendicular to that motion), which real input excites into metre-sized wandering.
inline constexpr double kAnchor = 0.5;

// ks, kd in SI for spring factor f (formula above).
inline double stiffness_si(double f) { return kBaseStiffness * f / (kTimeUnitS * kTimeUnitS); }
inline double damping_si(double f) { return kBaseDamping * f / kTimeUnitS; }

struct SpringDef {
    int a, b;
};
// apex-tip x3, tip-tip x3 (the tetrahedron's 6 edges), centre-tip x3.
inline constexpr std::array<SpringDef, kSpringCount> kSprings = {{{kApex, kTip0 + 0},
                                                                  {kApex, kTip0 + 1},
                                                                  {kApex, kTip0 + 2},
                                                                  {kTip0 + 0, kTip0 + 1},
                                                                  {kTip0 + 1, kTip0 + 2},
                                                                  {kTip0 + 2, kTip0 + 0},
                                                                  {kCentre, kTip0 + 0},
                                                                  {kCentre, kTip0 + 1},
                                                                  {kCentre, kTip0 + 2}}};
std::string particle_name(int p);  // "apex", "tip0".., "centre"
std::string spring_name(int s);    // "apex-tip0", ...

// Inputs to one RK4 stage: the kinematic centre and the spring parameters at that time.
struct StageInputs {
    Vec3 centre{0.0};  // apex-relative
    Vec3 centre_velocity{0.0};
    double rest_scale = 1.0;
    double ks = 0.0, kd = 0.0;  // SI
};

class Lattice {
public:
    Lattice() = default;
    // Rest positions relative to the apex; the centre rests at the tetrahedron's centroid.
    explicit Lattice(const std::array<Vec3, kBranchCount>& tips_rest);

    const std::array<Vec3, kBranchCount>& tip_positions() const { return m_x; }
    const std::array<Vec3, kBranchCount>& tip_velocities() const { return m_v; }
    const Vec3& centre_rest() const { return m_centre_rest; }
    double rest_length(int spring) const { return m_rest[static_cast<std::size_t>(spring)]; }
    // The centre's position for breathing scale s and CoM offset d: s * c0 + d.
    Vec3 centre_at(double rest_scale, const Vec3& offset) const {
        return m_centre_rest * rest_scale + offset;
    }

    // One classic RK4 step of length dt; in0/in_half/in1 are the inputs at t, t + dt/2, t + dt.
    void step_rk4(double dt, const StageInputs& in0, const StageInputs& in_half,
                  const StageInputs& in1);

    // Accelerations of the tips for positions x, velocities v (no allocation).
    void accelerations(const std::array<Vec3, kBranchCount>& x,
                       const std::array<Vec3, kBranchCount>& v, const StageInputs& in,
                       std::array<Vec3, kBranchCount>& acc) const;

    // Positions of all 5 particles (apex-relative) for centre position c.
    std::array<Vec3, kParticleCount> particles(const Vec3& centre) const;
    double spring_length(int spring, const Vec3& centre) const;

    // Replace the state (tests).
    void set_state(const std::array<Vec3, kBranchCount>& x,
                   const std::array<Vec3, kBranchCount>& v) {
        m_x = x;
        m_v = v;
    }

private:
    std::array<Vec3, kBranchCount> m_x{}, m_v{}, m_x0{};
    Vec3 m_centre_rest{0.0};
    std::array<double, kSpringCount> m_rest{};
};

// Single damped spring (mass m on a spring to a fixed point, 1-D) stepped by the same RK4 as the
// lattice; for the convergence-order test. Returns x after `steps` steps of dt from (x0, v0).
double rk4_single_spring(double m, double k, double c, double x0, double v0, double dt, int steps);

}  // namespace iamatree::sim
