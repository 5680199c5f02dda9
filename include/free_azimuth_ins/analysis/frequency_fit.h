// Least-squares sinusoid fitting for tilt records (uniform or non-uniform sampling):
//   one frequency:  y = A cos(w t) + B sin(w t) + C [+ D t]
//   two frequencies: y = sum_k (A_k cos(w_k t) + B_k sin(w_k t)) + C [+ D t]
// The amplitudes are linear, so the frequencies are found by variable projection: for each
// trial w the linear least squares gives A, B, C, D and the residual; only w is iterated
// (Levenberg-Marquardt on the projected residual, Kaufman's Jacobian). The one-frequency fit
// starts from the peak of a periodogram and a Brent search of the projected residual; the
// two-frequency fit starts from given guesses. Internally t is mapped to [-1, 1] so the
// problem is well conditioned whatever the time origin and record length.
//
// Data errors (sizes, too few samples, non-finite values, times not strictly increasing)
// throw std::invalid_argument; bad options or guesses throw ConfigError naming the field.
#pragma once

#include <vector>

namespace fai {

struct FitOptions {
  bool fit_trend = false;  // also fit the linear drift D t
  // Band searched for the coarse estimate of fitSinusoid, rad/s. 0 means automatic: from half
  // a cycle per record to the Nyquist frequency of the median sample spacing.
  // The grid costs O(n) per point; a band needing over 400000 points is refused
  // (std::invalid_argument) rather than run for minutes.
  double omega_min = 0.0, omega_max = 0.0;
  int max_iterations = 100;  // Levenberg-Marquardt iterations
};

struct SinusoidComponent {
  double omega = 0.0;        // angular frequency, rad/s (> 0)
  double omega_sigma = 0.0;  // formal 1-sigma of omega from the residual scatter, rad/s
  double cosine = 0.0;       // A: coefficient of cos(w t), t as given (time origin t = 0)
  double sine = 0.0;         // B: coefficient of sin(w t)
  double amplitude = 0.0;    // sqrt(A^2 + B^2)
  double phase = 0.0;        // phi with A cos + B sin = amplitude cos(w t - phi), rad
};

struct SinusoidFit {
  std::vector<SinusoidComponent> components;  // one, or two in the order of the guesses
  double offset = 0.0;                        // C, at t = 0
  double trend = 0.0;                         // D per second (0 unless fit_trend)
  double rms_residual = 0.0;                  // sqrt(sum r^2 / n), units of y
  int iterations = 0;                         // Levenberg-Marquardt iterations taken
  bool converged = false;  // false: iteration limit, or a degenerate (rank-deficient) model
};

// Peak of the periodogram |sum z_i exp(-i w t_i)|^2 of the record with its mean and linear
// trend removed, on a grid of spacing pi/(2T) (T the record length) over [omega_min,
// omega_max] (0 = automatic as in FitOptions). Coarse: good to a fraction of 2 pi/T.
double periodogramPeak(const std::vector<double>& t, const std::vector<double>& y,
                       double omega_min = 0.0, double omega_max = 0.0);

SinusoidFit fitSinusoid(const std::vector<double>& t, const std::vector<double>& y,
                        const FitOptions& options = {});

// Both guesses must be positive and distinct; close frequencies (less than about one
// resolution cell 2 pi/T apart) need guesses well within that separation.
SinusoidFit fitTwoSinusoids(const std::vector<double>& t, const std::vector<double>& y,
                            double omega1_guess, double omega2_guess,
                            const FitOptions& options = {});

}  // namespace fai
