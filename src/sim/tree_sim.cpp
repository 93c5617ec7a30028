#include "sim/tree_sim.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace iamatree::sim {

namespace {
std::array<Vec3, kBranchCount> relative_tips(const TreeParams& p) {
    return {p.tips[0] - p.apex, p.tips[1] - p.apex, p.tips[2] - p.apex};
}
}  // namespace

TreeSim::TreeSim(const TreeParams& params, mapping::Controls controls)
    : m_params(params),
      m_controls(std::move(controls)),
      m_lattice(relative_tips(params)),
      m_leaves(params.leaves, params.seed, params.tree_index, 1.0 / m_controls.rate_hz()) {}

StageInputs TreeSim::inputs_at(std::int64_t k, double frac) const {
    // Controls are linear between samples; the centre's path c(t) = s(t) c0 + d(t) is then linear
    // within a step, so its velocity over the step is (c(k+1) - c(k)) / dt.
    const mapping::ControlSample c = m_controls.at(k, frac);
    const mapping::ControlSample c0 = m_controls.at(k, 0.0), c1 = m_controls.at(k + 1, 0.0);
    StageInputs in;
    in.centre = m_lattice.centre_at(c.rest_length_scale, c.center_offset);
    in.centre_velocity = (m_lattice.centre_at(c1.rest_length_scale, c1.center_offset) -
                          m_lattice.centre_at(c0.rest_length_scale, c0.center_offset)) /
                         dt();
    in.rest_scale = c.rest_length_scale;
    in.ks = stiffness_si(c.spring_factor);
    in.kd = damping_si(c.spring_factor);
    return in;
}

void TreeSim::step() {
    const double h = dt();
    const StageInputs in0 = inputs_at(m_step, 0.0), in_half = inputs_at(m_step, 0.5),
                      in1 = inputs_at(m_step, 1.0);
    m_lattice.step_rk4(h, in0, in_half, in1);
    ++m_step;
    check_stable();
    const mapping::ControlSample c = m_controls.at(m_step, 0.0);
    const auto& x = m_lattice.tip_positions();
    m_leaves.emit(m_step, c, m_controls.leaf_velocity_unit_m_s(),
                  {m_params.apex + x[0], m_params.apex + x[1], m_params.apex + x[2]});
}

void TreeSim::check_stable() const {
    const mapping::ControlSample c = m_controls.at(m_step, 0.0);
    const Vec3 centre = m_lattice.centre_at(c.rest_length_scale, c.center_offset);
    int worst = -1;
    double worst_stretch = 0.0;
    bool finite = true;
    for (int i = 0; i < kBranchCount; ++i) {
        const Vec3& x = m_lattice.tip_positions()[static_cast<std::size_t>(i)];
        const Vec3& v = m_lattice.tip_velocities()[static_cast<std::size_t>(i)];
        for (int a = 0; a < 3; ++a) finite = finite && std::isfinite(x[a]) && std::isfinite(v[a]);
    }
    for (int s = 0; s < kSpringCount; ++s) {
        const double len = m_lattice.spring_length(s, centre);
        const double stretch = len / (m_lattice.rest_length(s) * c.rest_length_scale);
        if (!std::isfinite(stretch)) {
            worst = s;
            worst_stretch = stretch;
            finite = false;
            break;
        }
        if (stretch > worst_stretch) worst = s, worst_stretch = stretch;
    }
    if (finite && worst_stretch <= kExplodeStretch) return;
    std::ostringstream msg;
    msg << "tree '" << m_params.name << "': the simulation became unstable at step " << m_step
        << " (t = " << time_s() << " s): spring "
        << (worst >= 0 ? spring_name(worst) : std::string("?"))
        << (finite ? " is stretched to " : " has a non-finite length");
    if (finite) msg << worst_stretch << " x its rest length";
    msg << " (spring_factor " << c.spring_factor
        << "); lower the spring_factor range of the mapping (docs/MAPPING.md)";
    throw_input_error(SourceLoc{}, msg.str());
}

TreeState TreeSim::state(bool with_leaves) const {
    TreeState s;
    const mapping::ControlSample c = m_controls.at(m_step, 0.0);
    s.controls = c;
    const Vec3 centre = m_lattice.centre_at(c.rest_length_scale, c.center_offset);
    const auto rel = m_lattice.particles(centre);
    const StageInputs in = inputs_at(m_step, 0.0);
    for (int p = 0; p < kParticleCount; ++p)
        s.particles[static_cast<std::size_t>(p)] = m_params.apex + rel[static_cast<std::size_t>(p)];
    s.velocities[kApex] = Vec3(0.0);
    for (int b = 0; b < kBranchCount; ++b)
        s.velocities[static_cast<std::size_t>(kTip0 + b)] =
            m_lattice.tip_velocities()[static_cast<std::size_t>(b)];
    s.velocities[kCentre] = in.centre_velocity;
    for (int b = 0; b < kBranchCount; ++b) {
        SplineState& sp = s.splines[static_cast<std::size_t>(b)];
        sp.p0 = m_params.apex;                                     // trunk end, fixed
        sp.m0 = Vec3(0.0, 0.0, 1.0);                               // paper: G1 out of the trunk
        sp.p1 = s.particles[static_cast<std::size_t>(kTip0 + b)];  // branch tip from the MSS
        sp.m1 = Vec3(0.0, 0.0, c.m1_z);                            // m1.z <- -scaled ShapeD
    }
    if (with_leaves) s.leaves = m_leaves.snapshot(m_step);
    return s;
}

}  // namespace iamatree::sim
