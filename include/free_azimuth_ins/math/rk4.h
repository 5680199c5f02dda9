// The classical fourth-order Runge-Kutta step, written once for the blocks that integrate an
// ODE inside a loop step (second-order pendulums, the housings' precession, the seed's
// navigation equations (2.56)).
#pragma once

namespace fai {

// One step of y' = f(s, y) with the state advanced by dt while the time argument runs
// s0 -> s_mid -> s1 (callers use a scaled time s over the loop step, so dt != s1 - s0; they
// pass the three times as they compute them). Y is an Eigen vector.
template <class Y, class F>
Y rk4Step(F&& f, const Y& y, double dt, double s0, double s_mid, double s1) {
  const Y k1 = f(s0, y);
  const Y k2 = f(s_mid, Y(y + 0.5 * dt * k1));
  const Y k3 = f(s_mid, Y(y + 0.5 * dt * k2));
  const Y k4 = f(s1, Y(y + dt * k3));
  return y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace fai
