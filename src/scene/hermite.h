#pragma once
// Cubic Hermite curve of the paper's equation (1), on t in [0, 1]:
//   p(t) = (2t³-3t²+1)p0 + (t³-2t²+t)m0 + (-2t³+3t²)p1 + (t³-t²)m1
// and its derivative
//   p'(t) = (6t²-6t)p0 + (3t²-4t+1)m0 + (-6t²+6t)p1 + (3t²-2t)m1.
// Header-only and templated on the vector type so the simulation (double), the renderer and the
// exporter (float) evaluate exactly the same curve. V needs V*S and V+V (GLM vectors do).
namespace iamatree::scene {

template <class V, class S = typename V::value_type>
constexpr V hermite_point(const V& p0, const V& m0, const V& p1, const V& m1, S t) {
    const S t2 = t * t, t3 = t2 * t;
    const S h00 = S(2) * t3 - S(3) * t2 + S(1);
    const S h10 = t3 - S(2) * t2 + t;
    const S h01 = S(-2) * t3 + S(3) * t2;
    const S h11 = t3 - t2;
    return p0 * h00 + m0 * h10 + p1 * h01 + m1 * h11;
}

// dp/dt (not normalised; at t=0 it equals m0, at t=1 it equals m1).
template <class V, class S = typename V::value_type>
constexpr V hermite_tangent(const V& p0, const V& m0, const V& p1, const V& m1, S t) {
    const S t2 = t * t;
    const S d00 = S(6) * t2 - S(6) * t;
    const S d10 = S(3) * t2 - S(4) * t + S(1);
    const S d01 = S(-6) * t2 + S(6) * t;
    const S d11 = S(3) * t2 - S(2) * t;
    return p0 * d00 + m0 * d10 + p1 * d01 + m1 * d11;
}

}  // namespace iamatree::scene
