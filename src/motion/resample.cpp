#include "motion/resample.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace iamatree::motion {

double snap_frame_time(double frame_time_s) {
    if (!(frame_time_s > 0.0) || !std::isfinite(frame_time_s)) return frame_time_s;
    const double n = std::round(1.0 / frame_time_s);
    if (n < 1.0) return frame_time_s;
    const double snapped = 1.0 / n;
    // Relative tolerance 1e-4 (docs/DESCRIPTORS.md spec §0.1): 0.0333333 -> 1/30, 0.0083333 ->
    // 1/120.
    if (std::abs(frame_time_s - snapped) <= 1e-4 * snapped) return snapped;
    return frame_time_s;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Natural cubic spline through y[0..n-1] at uniform spacing h, evaluated at the output times
// that fall in [t0, t0 + (n-1) h]. Second derivatives M solve (Thomas algorithm)
//   M[i-1] + 4 M[i] + M[i+1] = 6 / h^2 (y[i+1] - 2 y[i] + y[i-1]),  M[0] = M[n-1] = 0,
// and on [t_i, t_i+1] with a = (t_i+1 - t)/h, b = 1 - a:
//   S(t) = a y_i + b y_i+1 + ((a^3 - a) M_i + (b^3 - b) M_i+1) h^2 / 6.
struct RunSpline {
    std::vector<Vec3> m;  // second derivatives
    std::vector<Vec3> c;  // Thomas scratch (modified super-diagonal)
    std::vector<double> cp;
};

void spline_run(const Motion& in, int point, int first, int count, double dt, double rate,
                int out_frames, Motion& out, RunSpline& s) {
    const int n_out_points = out.point_count();
    const double t0 = first * dt;
    const double t1 = (first + count - 1) * dt;
    // Output indices j with t0 <= j / rate <= t1 (with a tiny tolerance for rounding).
    const double eps = 1e-9 * dt;
    int j0 = static_cast<int>(std::ceil((t0 - eps) * rate));
    int j1 = static_cast<int>(std::floor((t1 + eps) * rate));
    if (j0 < 0) j0 = 0;
    if (j1 > out_frames - 1) j1 = out_frames - 1;
    if (j0 > j1) return;
    auto y = [&](int i) { return in.at(first + i, point); };
    if (count == 1) {
        for (int j = j0; j <= j1; ++j)
            out.positions[static_cast<std::size_t>(j) * n_out_points + point] = y(0);
        return;
    }
    s.m.assign(count, Vec3(0.0));
    if (count > 2) {
        // Interior unknowns M[1..n-2]; tridiagonal (1, 4, 1).
        const int k = count - 2;
        s.cp.assign(k, 0.0);
        s.c.assign(k, Vec3(0.0));
        const double f = 6.0 / (dt * dt);
        for (int i = 0; i < k; ++i) {
            const Vec3 rhs = f * (y(i + 2) - 2.0 * y(i + 1) + y(i));
            const double denom = 4.0 - (i > 0 ? s.cp[i - 1] : 0.0);
            s.cp[i] = 1.0 / denom;
            s.c[i] = (rhs - (i > 0 ? s.c[i - 1] : Vec3(0.0))) / denom;
        }
        for (int i = k - 1; i >= 0; --i) {
            s.m[i + 1] = s.c[i] - (i + 1 < k ? s.cp[i] * s.m[i + 2] : Vec3(0.0));
        }
    }
    const double h2_6 = dt * dt / 6.0;
    for (int j = j0; j <= j1; ++j) {
        const double u = (j / rate - t0) / dt;  // position in input frames from `first`
        int i = static_cast<int>(std::floor(u));
        if (i < 0) i = 0;
        if (i > count - 2) i = count - 2;
        const double b = u - i;
        const double a = 1.0 - b;
        Vec3 v = a * y(i) + b * y(i + 1) +
                 ((a * a * a - a) * s.m[i] + (b * b * b - b) * s.m[i + 1]) * h2_6;
        out.positions[static_cast<std::size_t>(j) * n_out_points + point] = v;
    }
}

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

int resampled_frame_count(const Motion& m, double rate_hz) {
    if (m.frame_count <= 0) return 0;
    const double last_t = (m.frame_count - 1) * snap_frame_time(1.0 / m.fps);
    // Tolerance so that e.g. 137 frames at 1/30 s give exactly 4.5333.. * 200 + 1 samples.
    const double jmax = std::floor(last_t * rate_hz + 1e-6);
    if (jmax > 5e8) throw_input_error(m.source, 0, "resampled motion would be too long");
    return static_cast<int>(jmax) + 1;
}

Motion resample(const Motion& m, double rate_hz) {
    if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
        throw_input_error(m.source, 0,
                          "resampling rate must be > 0 Hz (got " + std::to_string(rate_hz) + ")");
    if (!(m.fps > 0.0) || !std::isfinite(m.fps))
        throw_input_error(m.source, 0,
                          "motion has no valid frame rate (fps " + std::to_string(m.fps) + ")");
    Motion out;
    out.source = m.source;
    out.format = m.format;
    out.point_names = m.point_names;
    out.roles = m.roles;
    out.units_in = m.units_in;
    out.up_axis_in = m.up_axis_in;
    out.stature_m = m.stature_m;
    out.fps = rate_hz;
    const double dt = snap_frame_time(1.0 / m.fps);
    out.frame_count = resampled_frame_count(m, rate_hz);
    if (out.frame_count == 0) return out;
    out.positions.assign(static_cast<std::size_t>(out.frame_count) * m.point_names.size(),
                         Vec3(kNaN));
    RunSpline scratch;
    for (int p = 0; p < m.point_count(); ++p) {
        int f = 0;
        while (f < m.frame_count) {
            while (f < m.frame_count && !finite(m.at(f, p))) ++f;
            if (f >= m.frame_count) break;
            int e = f;
            while (e < m.frame_count && finite(m.at(e, p))) ++e;
            spline_run(m, p, f, e - f, dt, rate_hz, out.frame_count, out, scratch);
            f = e;
        }
    }
    return out;
}

}  // namespace iamatree::motion
