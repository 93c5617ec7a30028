#include "descriptors/lowpass.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace iamatree::descriptors {
namespace {

struct Biquad {
    double b0, b1, b2, a1, a2;
};

// RBJ low-pass biquad (bilinear transform, pre-warped cutoff).
Biquad lowpass_biquad(double fc, double fs, double q) {
    const double w0 = 2.0 * kPi * fc / fs, cw = std::cos(w0), alpha = std::sin(w0) / (2.0 * q);
    const double a0 = 1.0 + alpha;
    return {(1.0 - cw) / 2.0 / a0, (1.0 - cw) / a0, (1.0 - cw) / 2.0 / a0, -2.0 * cw / a0,
            (1.0 - alpha) / a0};
}

// Direct form II transposed, state started at the steady state of x[0] (DC gain 1).
void run(const Biquad& f, std::vector<double>& x) {
    if (x.empty()) return;
    const double c = x[0];
    double s2 = (f.b2 - f.a2) * c, s1 = (1.0 - f.b0) * c;
    for (double& v : x) {
        const double in = v;
        const double y = f.b0 * in + s1;
        s1 = f.b1 * in - f.a1 * y + s2;
        s2 = f.b2 * in - f.a2 * y;
        v = y;
    }
}

void filtfilt(const Biquad (&sections)[2], const double* in, int n, int pad,
              std::vector<double>& buf, double* out) {
    // Odd reflection: x(-m) = 2x(0) - x(m), x(n-1+m) = 2x(n-1) - x(n-1-m).
    pad = std::min(pad, n - 1);
    buf.resize(static_cast<std::size_t>(n + 2 * pad));
    for (int m = pad; m >= 1; --m) buf[static_cast<std::size_t>(pad - m)] = 2.0 * in[0] - in[m];
    for (int k = 0; k < n; ++k) buf[static_cast<std::size_t>(pad + k)] = in[k];
    for (int m = 1; m <= pad; ++m)
        buf[static_cast<std::size_t>(pad + n - 1 + m)] = 2.0 * in[n - 1] - in[n - 1 - m];
    for (const Biquad& s : sections) run(s, buf);
    std::reverse(buf.begin(), buf.end());
    for (const Biquad& s : sections) run(s, buf);
    std::reverse(buf.begin(), buf.end());
    for (int k = 0; k < n; ++k) out[k] = buf[static_cast<std::size_t>(pad + k)];
}

}  // namespace

void lowpass_positions(std::vector<Vec3>& positions, int frames, int points, double rate_hz,
                       double cutoff_hz) {
    if (!(cutoff_hz > 0.0 && cutoff_hz < 0.5 * rate_hz)) {
        std::ostringstream m;
        m << "low-pass cutoff " << cutoff_hz
          << " Hz must be above 0 and below half the analysis rate (" << 0.5 * rate_hz << " Hz)";
        throw_input_error("", 0, m.str());
    }
    const Biquad sections[2] = {
        lowpass_biquad(cutoff_hz, rate_hz, 1.0 / (2.0 * std::cos(kPi / 8.0))),
        lowpass_biquad(cutoff_hz, rate_hz, 1.0 / (2.0 * std::cos(3.0 * kPi / 8.0)))};
    const int pad = static_cast<int>(std::ceil(3.0 * rate_hz / cutoff_hz));
    std::vector<double> series(static_cast<std::size_t>(frames)), filtered(series.size()), buf;
    for (int i = 0; i < points; ++i)
        for (int c = 0; c < 3; ++c) {
            for (int k = 0; k < frames; ++k)
                series[static_cast<std::size_t>(k)] =
                    positions[static_cast<std::size_t>(k) * points + i][c];
            filtered = series;
            int k = 0;
            while (k < frames) {  // finite runs
                while (k < frames && std::isnan(series[static_cast<std::size_t>(k)])) ++k;
                const int start = k;
                while (k < frames && !std::isnan(series[static_cast<std::size_t>(k)])) ++k;
                if (k - start >= 2)
                    filtfilt(sections, &series[static_cast<std::size_t>(start)], k - start, pad,
                             buf, &filtered[static_cast<std::size_t>(start)]);
            }
            for (int q = 0; q < frames; ++q)
                positions[static_cast<std::size_t>(q) * points + i][c] =
                    filtered[static_cast<std::size_t>(q)];
        }
}

}  // namespace iamatree::descriptors
