// What the blocks of the scheme hand on to each other once per loop step.
//
// Every exchanged signal is a polynomial of degree <= 4 over the coming step [t_k, t_k + h], in
// the scaled time s = (t - t_k) / h. States (platform attitude, integrator moments) are handed on
// as their Taylor expansion at t_k; the exogenous truth and algebraic outputs (specific force,
// pendulum angles) as the L2 projection of the signal over the step onto cubics, computed with
// Gauss-Legendre quadrature split at the route's breakpoints (where the jerk jumps). An L2
// projection keeps the signal's moments of order 0..3 over the step exactly, so an integrator
// that integrates the handed-on polynomial gets the step integral, and its first moments, right
// even when the acceleration has a kink inside the step. A zero-order hold (the value at t_k
// held over the step) has a first-order error in h instead; `degraded()` gives that and the
// first-order hold for comparison (exchange_order 0 and 1).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace fai {

// Four-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 7.
struct GaussLegendre4 {
  static constexpr int kNodes = 4;
  static constexpr std::array<double, 4> node = {
      0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563,
      0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
  static constexpr std::array<double, 4> weight = {
      0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461, 0.5 * 0.6521451548625461,
      0.5 * 0.3478548451374538};
};

// Four-point Gauss-Lobatto rule on [0, 1]: exact for polynomials of degree <= 5, with nodes at
// both ends, so a step's last node is the next step's first (the truth is sampled 3 times a
// step instead of 4 + 1).
struct GaussLobatto4 {
  static constexpr int kNodes = 4;
  static constexpr std::array<double, 4> node = {0.0, 0.5 - 0.5 / 2.23606797749978969641,
                                                 0.5 + 0.5 / 2.23606797749978969641, 1.0};
  static constexpr std::array<double, 4> weight = {1.0 / 12.0, 5.0 / 12.0, 5.0 / 12.0, 1.0 / 12.0};
};

// Three-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 5.
struct GaussLegendre3 {
  static constexpr std::array<double, 3> node = {0.5 - 0.5 * 0.7745966692414834, 0.5,
                                                 0.5 + 0.5 * 0.7745966692414834};
  static constexpr std::array<double, 3> weight = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
};

template <int Dim>
struct StepPoly {
  static constexpr int kCoeffs = 5;
  using Vec = Eigen::Matrix<double, Dim, 1>;
  using Coeffs = Eigen::Matrix<double, Dim, kCoeffs>;

  double h = 0.0;             // step length, s
  Coeffs c = Coeffs::Zero();  // x(s) = sum_j c.col(j) s^j

  Vec value(double s) const {
    Vec v = c.col(kCoeffs - 1);
    for (int j = kCoeffs - 2; j >= 0; --j)
      v = v * s + c.col(j);
    return v;
  }
  // d/dt at scaled time s.
  Vec rate(double s) const {
    Vec v = (kCoeffs - 1) * c.col(kCoeffs - 1);
    for (int j = kCoeffs - 2; j >= 1; --j)
      v = v * s + j * c.col(j);
    return v / h;
  }
  // d2/dt2 at scaled time s.
  Vec rate2(double s) const {
    Vec v = (kCoeffs - 1) * (kCoeffs - 2) * c.col(kCoeffs - 1);
    for (int j = kCoeffs - 2; j >= 2; --j)
      v = v * s + double(j * (j - 1)) * c.col(j);
    return v / (h * h);
  }
  // Integral over [t_k, t_k + s h].
  Vec integral(double s) const {
    Vec v = c.col(kCoeffs - 1) / kCoeffs;
    for (int j = kCoeffs - 2; j >= 0; --j)
      v = v * s + c.col(j) / (j + 1);
    return v * s * h;
  }
  bool allFinite() const { return std::isfinite(h) && c.allFinite(); }

  static StepPoly constant(double h, const Vec& x) {
    StepPoly p;
    p.h = h;
    p.c.col(0) = x;
    return p;
  }
  // From the value and time derivatives at t_k (d1 = dx/dt, ...).
  static StepPoly taylor(double h, const Vec& x, const Vec& d1, const Vec& d2 = Vec::Zero(),
                         const Vec& d3 = Vec::Zero()) {
    StepPoly p;
    p.h = h;
    p.c.col(0) = x;
    p.c.col(1) = d1 * h;
    p.c.col(2) = d2 * (h * h / 2.0);
    p.c.col(3) = d3 * (h * h * h / 6.0);
    return p;
  }
  // x0 + integral of this polynomial: one degree higher, so the top coefficient must be zero.
  StepPoly integrated(const Vec& x0, double gain = 1.0) const {
    StepPoly p;
    p.h = h;
    p.c.col(0) = x0;
    for (int j = 0; j + 1 < kCoeffs; ++j)
      p.c.col(j + 1) = c.col(j) * (gain * h / (j + 1));
    return p;
  }
  // What a zero-order (order 0) or first-order (order 1) hold would hand on instead.
  StepPoly degraded(int order) const {
    if (order >= 3)
      return *this;
    StepPoly p;
    p.h = h;
    p.c.col(0) = value(0.0);
    if (order >= 1)
      p.c.col(1) = rate(0.0) * h;
    return p;
  }
};

using StepPoly1 = StepPoly<1>;
using StepPoly2 = StepPoly<2>;
using StepPoly3 = StepPoly<3>;

// Cubic with the given moments m_j = integral over [0, 1] of x(s) P_j(s) ds (shifted Legendre
// polynomials P_0..P_3): the L2 projection of any signal with those moments.
template <int Dim>
StepPoly<Dim> cubicFromLegendreMoments(double h, const Eigen::Matrix<double, Dim, 1> (&m)[4]) {
  const auto a0 = m[0];
  const Eigen::Matrix<double, Dim, 1> a1 = 3.0 * m[1], a2 = 5.0 * m[2], a3 = 7.0 * m[3];
  StepPoly<Dim> p;
  p.h = h;
  p.c.col(0) = a0 - a1 + a2 - a3;
  p.c.col(1) = 2.0 * a1 - 6.0 * a2 + 12.0 * a3;
  p.c.col(2) = 6.0 * a2 - 30.0 * a3;
  p.c.col(3) = 20.0 * a3;
  return p;
}

template <int Dim>
void accumulateLegendreMoments(double s, const Eigen::Matrix<double, Dim, 1>& weighted_value,
                               Eigen::Matrix<double, Dim, 1> (&m)[4]) {
  m[0] += weighted_value;
  m[1] += weighted_value * (2.0 * s - 1.0);
  m[2] += weighted_value * ((6.0 * s - 6.0) * s + 1.0);
  m[3] += weighted_value * (((20.0 * s - 30.0) * s + 12.0) * s - 1.0);
}

// L2 projection onto cubics over [t0, t0 + h] of f(t), integrated piecewise between the given
// breakpoints (sorted, strictly inside the step) so that kinks of f do not spoil the moments.
// Rule: GaussLegendre4 (default) or GaussLobatto4. With breakpoints each piece gets the rule;
// f must then be continuous at the breakpoints (only its derivative may jump), since a Lobatto
// node sits on each of them.
template <int Dim, class Rule = GaussLegendre4, class F>
StepPoly<Dim> projectCubic(double t0, double h, const double* breakpoints, int n_breakpoints,
                           F&& f) {
  using Vec = Eigen::Matrix<double, Dim, 1>;
  Vec m[4] = {Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero()};
  double a = 0.0;
  for (int piece = 0; piece <= n_breakpoints; ++piece) {
    const double b = piece < n_breakpoints ? (breakpoints[piece] - t0) / h : 1.0;
    const double w = b - a;
    if (w > 0.0) {
      for (int i = 0; i < Rule::kNodes; ++i) {
        const double s = a + w * Rule::node[i];
        const Vec fs = f(t0 + s * h);
        accumulateLegendreMoments<Dim>(s, Vec(fs * (w * Rule::weight[i])), m);
      }
    }
    a = b;
  }
  return cubicFromLegendreMoments<Dim>(h, m);
}

// The cubic through values at the four Gauss nodes of the step (equal to the L2 projection by
// 4-point Gauss quadrature: the step integral is kept to degree 7).
template <int Dim>
StepPoly<Dim> cubicFromGaussNodes(double h,
                                  const std::array<Eigen::Matrix<double, Dim, 1>, 4>& values) {
  using Vec = Eigen::Matrix<double, Dim, 1>;
  Vec m[4] = {Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero()};
  for (int i = 0; i < 4; ++i)
    accumulateLegendreMoments<Dim>(GaussLegendre4::node[i],
                                   Vec(values[i] * GaussLegendre4::weight[i]), m);
  return cubicFromLegendreMoments<Dim>(h, m);
}

}  // namespace fai
