#include "free_azimuth_ins/analysis/frequency_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "free_azimuth_ins/config/config_error.h"

namespace fai {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The record on tau in [-1, 1]: t = tc + th tau, so a frequency w becomes nu = w th. This keeps
// the basis columns O(1) and the Jacobian well scaled whatever the time origin.
struct Record {
  VectorXd tau, y;
  double tc = 0.0, th = 1.0, median_dt = 0.0;
};

Record prepare(const std::vector<double>& t, const std::vector<double>& y, size_t parameters,
               const std::string& who) {
  if (t.size() != y.size())
    throw std::invalid_argument(who + ": t has " + std::to_string(t.size()) +
                                " samples but y has " + std::to_string(y.size()));
  if (t.size() <= parameters)
    throw std::invalid_argument(who + ": " + std::to_string(t.size()) +
                                " samples are too few for " + std::to_string(parameters) +
                                " parameters (need at least " + std::to_string(parameters + 1) +
                                ")");
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]))
      throw std::invalid_argument(who + ": t[" + std::to_string(i) + "] = " + formatValue(t[i]) +
                                  " is not finite");
    if (!std::isfinite(y[i]))
      throw std::invalid_argument(who + ": y[" + std::to_string(i) + "] = " + formatValue(y[i]) +
                                  " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument(who + ": times must be strictly increasing, but t[" +
                                  std::to_string(i) + "] = " + formatValue(t[i]) + " follows t[" +
                                  std::to_string(i - 1) + "] = " + formatValue(t[i - 1]));
  }
  Record r;
  const Index n = static_cast<Index>(t.size());
  r.tc = 0.5 * (t.front() + t.back());
  r.th = 0.5 * (t.back() - t.front());
  r.tau.resize(n);
  r.y.resize(n);
  std::vector<double> dt(t.size() - 1);
  for (Index i = 0; i < n; ++i) {
    r.tau(i) = (t[i] - r.tc) / r.th;
    r.y(i) = y[i];
    if (i > 0)
      dt[i - 1] = t[i] - t[i - 1];
  }
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  r.median_dt = dt[dt.size() / 2];
  return r;
}

void checkOptions(const FitOptions& o) {
  requireNonNegative("FitOptions.omega_min", o.omega_min);
  requireNonNegative("FitOptions.omega_max", o.omega_max);
  if (o.max_iterations < 1)
    throw ConfigError("FitOptions.max_iterations", std::to_string(o.max_iterations),
                      "must be >= 1");
}

// Linear basis [cos(nu_k tau), sin(nu_k tau)]_k, 1 [, tau].
MatrixXd basis(const Record& r, const VectorXd& nu, bool trend) {
  const Index n = r.tau.size(), m = nu.size();
  MatrixXd M(n, 2 * m + 1 + (trend ? 1 : 0));
  for (Index k = 0; k < m; ++k) {
    M.col(2 * k) = (nu(k) * r.tau.array()).cos().matrix();
    M.col(2 * k + 1) = (nu(k) * r.tau.array()).sin().matrix();
  }
  M.col(2 * m).setOnes();
  if (trend)
    M.col(2 * m + 1) = r.tau;
  return M;
}

struct Projection {
  VectorXd coef, resid;
  MatrixXd J;  // d resid / d nu, Kaufman's form -P_perp (dM/dnu) coef
  double cost = std::numeric_limits<double>::infinity();
  bool full_rank = false;
};

// Variable projection: the linear coefficients for fixed nu, and optionally the Jacobian.
Projection project(const Record& r, const VectorXd& nu, bool trend, bool jacobian) {
  const MatrixXd M = basis(r, nu, trend);
  Eigen::ColPivHouseholderQR<MatrixXd> qr(M.rows(), M.cols());
  qr.setThreshold(1e-10);  // near-equal frequencies: report rank loss, not huge amplitudes
  qr.compute(M);
  Projection p;
  p.full_rank = qr.rank() == M.cols();
  p.coef = qr.solve(r.y);
  p.resid = r.y - M * p.coef;
  p.cost = p.resid.squaredNorm();
  if (jacobian) {
    p.J.resize(M.rows(), nu.size());
    for (Index k = 0; k < nu.size(); ++k) {
      const VectorXd d = (r.tau.array() * (p.coef(2 * k + 1) * M.col(2 * k).array() -
                                           p.coef(2 * k) * M.col(2 * k + 1).array()))
                             .matrix();
      p.J.col(k) = -(d - M * qr.solve(d));
    }
  }
  return p;
}

struct Grid {
  double nu0 = 0.0, dnu = 0.0;
  Index count = 0;
};

// Frequency grid with spacing at most pi/(2T): the nearest point to a spectral peak is within a
// quarter of the main lobe's half-width, where the lobe is still > 0.9 of its height.
Grid makeGrid(const Record& r, double omega_min, double omega_max) {
  const double T = 2.0 * r.th;
  const double wmin = omega_min > 0.0 ? omega_min : M_PI / T;
  const double wmax = omega_max > 0.0 ? omega_max : M_PI / r.median_dt;
  if (!(wmax > wmin))
    throw ConfigError("FitOptions.omega_max", formatValue(wmax),
                      "must exceed omega_min = " + formatValue(wmin) + " rad/s");
  const double dw = M_PI / (2.0 * T);
  const double cells = std::ceil((wmax - wmin) / dw);
  constexpr double kMaxCells = 400000.0;  // O(n * cells) work: refuse silently slow searches
  if (cells > kMaxCells)
    throw std::invalid_argument("periodogram band [" + formatValue(wmin) + ", " +
                                formatValue(wmax) + "] rad/s needs " + formatValue(cells) +
                                " grid points (limit 400000); narrow it with "
                                "FitOptions.omega_min/omega_max");
  Grid g;
  g.count = static_cast<Index>(cells) + 1;
  g.nu0 = wmin * r.th;
  g.dnu = (wmax - wmin) / cells * r.th;
  return g;
}

// Index of the periodogram peak of the record with mean and trend removed (they would leak
// into the lowest frequencies). exp(i nu tau) is advanced by a rotation per grid step and
// re-seeded every 64 steps, so the drift stays at the 1e-14 level.
Index periodogramIndex(const Record& r, const Grid& g) {
  const Index n = r.tau.size();
  MatrixXd L(n, 2);
  L.col(0).setOnes();
  L.col(1) = r.tau;
  const VectorXd z = r.y - L * L.colPivHouseholderQr().solve(r.y);
  // Whole-array Eigen expressions so the sums and rotations vectorise.
  const Eigen::ArrayXd sc = (g.dnu * r.tau.array()).cos(), ss = (g.dnu * r.tau.array()).sin();
  Eigen::ArrayXd c(n), s(n), cn(n);
  Index best = 0;
  double best_power = -1.0;
  for (Index k = 0; k < g.count; ++k) {
    if (k % 64 == 0) {
      const double nu = g.nu0 + static_cast<double>(k) * g.dnu;
      c = (nu * r.tau.array()).cos();
      s = (nu * r.tau.array()).sin();
    }
    const double re = (z.array() * c).sum(), im = (z.array() * s).sum();
    cn = c * sc - s * ss;
    s = s * sc + c * ss;
    c.swap(cn);
    const double power = re * re + im * im;
    if (power > best_power) {
      best_power = power;
      best = k;
    }
  }
  return best;
}

// Brent's minimisation (golden section with parabolic steps) of f on [a, b].
template <class F>
double brentMinimize(F f, double a, double b, double tol_rel) {
  constexpr double kGold = 0.3819660112501051;  // (3 - sqrt 5) / 2
  double x = a + kGold * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b), tol = tol_rel * std::abs(x) + 1e-300, t2 = 2.0 * tol;
    if (std::abs(x - m) <= t2 - 0.5 * (b - a))
      break;
    bool golden = true;
    if (std::abs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0)
        p = -p;
      q = std::abs(q);
      const double e_old = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_old) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < t2 || b - u < t2)
          d = std::copysign(tol, m - x);
        golden = false;
      }
    }
    if (golden) {
      e = (x >= m) ? a - x : b - x;
      d = kGold * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + std::copysign(tol, d);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

struct Refined {
  VectorXd nu;
  Projection proj;
  int iterations = 0;
  bool converged = false;
};

// Levenberg-Marquardt on the projected residual, nonlinear in nu only. Stops when a step no
// longer changes nu beyond rounding or no damped step lowers the cost (the minimum, to
// machine precision).
Refined refine(const Record& r, const VectorXd& nu0, bool trend, int max_iterations) {
  Refined out;
  out.nu = nu0;
  out.proj = project(r, nu0, trend, true);
  double mu = 1e-3;
  while (out.iterations < max_iterations && out.proj.full_rank) {
    const Projection& P = out.proj;
    const MatrixXd A = P.J.transpose() * P.J;
    const VectorXd grad = P.J.transpose() * P.resid;
    const double scale = A.diagonal().maxCoeff();
    if (!(scale > 0.0))
      break;  // a zero amplitude: its frequency is undefined
    if (grad.isZero(0.0)) {
      out.converged = true;
      break;
    }
    ++out.iterations;
    bool accepted = false;
    double rel_step = 0.0;
    for (; mu < 1e16; mu *= 10.0) {
      MatrixXd Ad = A;
      for (Index i = 0; i < A.rows(); ++i)
        Ad(i, i) += mu * std::max(A(i, i), 1e-12 * scale);
      const VectorXd delta = Ad.ldlt().solve(-grad);
      const VectorXd trial = out.nu + delta;
      if ((trial.array() <= 0.0).any() || !trial.allFinite())
        continue;
      Projection T = project(r, trial, trend, true);
      if (T.full_rank && T.cost < P.cost) {
        rel_step = (delta.array().abs() / trial.array()).maxCoeff();
        out.nu = trial;
        out.proj = std::move(T);
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      out.converged = true;
      break;
    }
    mu = std::max(mu * 0.1, 1e-12);
    if (rel_step < 1e-15) {
      out.converged = true;
      break;
    }
  }
  return out;
}

// Back to the caller's time origin: cos(nu tau) = cos(w (t - tc)), c + d tau = c + d (t-tc)/th.
SinusoidFit finish(const Record& r, const Refined& f, bool trend) {
  const Index n = r.tau.size(), m = f.nu.size();
  const Index parameters = 3 * m + 1 + (trend ? 1 : 0);
  const Projection& P = f.proj;
  // Marginal covariance of nu: s^2 (J^T J)^-1 with the projected Jacobian (Schur complement).
  const double s2 = P.cost / static_cast<double>(n - parameters);
  const MatrixXd cov = s2 * (P.J.transpose() * P.J).ldlt().solve(MatrixXd::Identity(m, m));
  SinusoidFit out;
  for (Index k = 0; k < m; ++k) {
    SinusoidComponent c;
    c.omega = f.nu(k) / r.th;
    c.omega_sigma = std::sqrt(std::max(cov(k, k), 0.0)) / r.th;
    const double a = P.coef(2 * k), b = P.coef(2 * k + 1), wtc = c.omega * r.tc;
    c.cosine = a * std::cos(wtc) - b * std::sin(wtc);
    c.sine = a * std::sin(wtc) + b * std::cos(wtc);
    c.amplitude = std::hypot(a, b);
    c.phase = std::atan2(c.sine, c.cosine);
    out.components.push_back(c);
  }
  const double d = trend ? P.coef(2 * m + 1) : 0.0;
  out.trend = d / r.th;
  out.offset = P.coef(2 * m) - d * r.tc / r.th;
  out.rms_residual = std::sqrt(P.cost / static_cast<double>(n));
  out.iterations = f.iterations;
  out.converged = f.converged && P.full_rank;
  return out;
}

}  // namespace

double periodogramPeak(const std::vector<double>& t, const std::vector<double>& y, double omega_min,
                       double omega_max) {
  requireNonNegative("omega_min", omega_min);
  requireNonNegative("omega_max", omega_max);
  const Record r = prepare(t, y, 3, "periodogramPeak");
  const Grid g = makeGrid(r, omega_min, omega_max);
  return (g.nu0 + static_cast<double>(periodogramIndex(r, g)) * g.dnu) / r.th;
}

SinusoidFit fitSinusoid(const std::vector<double>& t, const std::vector<double>& y,
                        const FitOptions& options) {
  checkOptions(options);
  const bool trend = options.fit_trend;
  const Record r = prepare(t, y, trend ? 5 : 4, "fitSinusoid");
  const Grid g = makeGrid(r, options.omega_min, options.omega_max);
  const Index k = periodogramIndex(r, g);
  auto cost = [&](double nu) { return project(r, VectorXd::Constant(1, nu), trend, false).cost; };
  // The periodogram ignores the interplay with offset and trend: pick the neighbour with the
  // lowest projected residual, then bracket one grid step either side of it.
  double nu_best = g.nu0 + static_cast<double>(k) * g.dnu, best = cost(nu_best);
  for (Index i = std::max<Index>(0, k - 2); i <= std::min<Index>(g.count - 1, k + 2); ++i) {
    const double nu = g.nu0 + static_cast<double>(i) * g.dnu, ci = cost(nu);
    if (ci < best)
      best = ci, nu_best = nu;
  }
  const double lo = std::max(nu_best - g.dnu, 0.5 * nu_best), hi = nu_best + g.dnu;
  const double nu = brentMinimize(cost, lo, hi, 1e-9);
  return finish(r, refine(r, VectorXd::Constant(1, nu), trend, options.max_iterations), trend);
}

SinusoidFit fitTwoSinusoids(const std::vector<double>& t, const std::vector<double>& y,
                            double omega1_guess, double omega2_guess, const FitOptions& options) {
  checkOptions(options);
  requirePositive("omega1_guess", omega1_guess);
  requirePositive("omega2_guess", omega2_guess);
  if (omega1_guess == omega2_guess)
    throw ConfigError("omega2_guess", formatValue(omega2_guess), "must differ from omega1_guess");
  const bool trend = options.fit_trend;
  const Record r = prepare(t, y, trend ? 8 : 7, "fitTwoSinusoids");
  const Eigen::Vector2d nu(omega1_guess * r.th, omega2_guess * r.th);
  return finish(r, refine(r, nu, trend, options.max_iterations), trend);
}

}  // namespace fai
