#pragma once
// Classic fourth-order Runge-Kutta on a fixed-size state, shared by the lattice and its tests:
//   k1 = f(t, y), k2 = f(t + dt/2, y + dt/2 k1), k3 = f(t + dt/2, y + dt/2 k2), k4 = f(t + dt, y +
//   dt k3) y += dt/6 (k1 + 2 k2 + 2 k3 + k4)
// f(stage, y, dydt) with stage 0 -> t, 1 and 2 -> t + dt/2, 3 -> t + dt. No allocation.
#include <array>
#include <cstddef>

namespace iamatree::sim {

template <std::size_t N, class F>
void rk4_step(std::array<double, N>& y, double dt, F&& f) {
    std::array<double, N> k1, k2, k3, k4, tmp;
    f(0, y, k1);
    for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
    f(1, tmp, k2);
    for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
    f(2, tmp, k3);
    for (std::size_t i = 0; i < N; ++i) tmp[i] = y[i] + dt * k3[i];
    f(3, tmp, k4);
    for (std::size_t i = 0; i < N; ++i)
        y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace iamatree::sim
