// Random instrument errors with fixed bits: one std::mt19937_64 per instrument, seeded by a
// splitmix64 hash of (campaign seed, run index, instrument), and a normal transform written
// here (Box-Muller from 53-bit uniforms) instead of std::normal_distribution, whose output the
// standard leaves to the implementation. A run is therefore reproducible, and the library, the
// composed suite and separate nodes (each building its block from the same LoopSetup) draw the
// same numbers.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace fai {

// Which instrument a stream belongs to (part of its seed; never reorder, only append).
enum class Instrument : uint64_t {
  kGyroX = 1,
  kGyroY = 2,
  kGyroZ = 3,
  kPendulum7 = 7,
  kPendulum8 = 8,
  kIntegrator9 = 9,
  kIntegrator10 = 10,
  kDevice13 = 13,
  kDevice14 = 14,
  kStart = 20,  // the random initial conditions (tilt, azimuth, position, velocity)
};

// The seed and run index of one member of a Monte Carlo campaign (scenario key `random`).
struct RandomSeed {
  uint64_t seed = 0;
  uint64_t run = 0;
};

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline uint64_t streamSeed(const RandomSeed& s, Instrument which) {
  return splitmix64(splitmix64(splitmix64(s.seed) ^ s.run) ^ static_cast<uint64_t>(which));
}

class NoiseStream {
 public:
  NoiseStream() : NoiseStream(RandomSeed{}, Instrument::kStart) {}
  NoiseStream(const RandomSeed& s, Instrument which) : gen_(streamSeed(s, which)) {}
  // Uniform in (0, 1): 53 random bits, never exactly 0 (log below).
  double uniform() {
    return (static_cast<double>(gen_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  // Standard normal by Box-Muller; both values of a pair are used.
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * M_PI * u2;
    spare_ = r * std::sin(a);
    have_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

// The noise of one axis of one instrument, as a value held constant over each loop step of
// length h (what the block adds where its deterministic error enters):
//   constant     c ~ N(0, sigma_c^2), drawn once per run;
//   white        w_k = q n_k / sqrt(h), n_k ~ N(0, 1): its step integral w_k h has variance
//                q^2 h, the white noise of density q integrated over the step (for a gyro this
//                is the angle random walk N: the angle's variance grows as N^2 t);
//   Gauss-Markov b' = -b / tau + sqrt(2 sigma^2 / tau) white, exactly discretised:
//                b_{k+1} = e^{-h/tau} b_k + sigma sqrt(1 - e^{-2h/tau}) n_k, b_0 ~ N(0, sigma^2)
//                (stationary from the start), b_k held over step k;
//   random walk  r' = K white: r_{k+1} = r_k + K sqrt(h) n_k, r_0 = 0, r_k held over step k.
// Draws happen only for nonzero terms, in a fixed order, so a zero budget draws nothing.
struct NoiseTerms {
  double constant_sigma = 0.0;
  double white_density = 0.0;  // q, per sqrt(s) of the unit (rate: angle / sqrt(s))
  double gm_sigma = 0.0;
  double gm_tau = 1.0;        // s, > 0
  double walk_density = 0.0;  // K, unit / sqrt(s)
  bool any() const {
    return constant_sigma != 0.0 || white_density != 0.0 || gm_sigma != 0.0 || walk_density != 0.0;
  }
};

class NoiseProcess {
 public:
  NoiseProcess() = default;
  NoiseProcess(const NoiseTerms& terms, double h, const RandomSeed& seed, Instrument which)
      : t_(terms), h_(h), rng_(seed, which), phi_(std::exp(-h / terms.gm_tau)) {
    if (t_.constant_sigma != 0.0)
      c_ = t_.constant_sigma * rng_.normal();
    if (t_.gm_sigma != 0.0)
      b_ = t_.gm_sigma * rng_.normal();
    gm_q_ = t_.gm_sigma * std::sqrt(-std::expm1(-2.0 * h / t_.gm_tau));
  }
  // The value over the next step (call once per step, in step order).
  double next() {
    double v = c_ + b_ + r_;
    if (t_.white_density != 0.0)
      v += t_.white_density * rng_.normal() / std::sqrt(h_);
    // Advance the coloured states to the following step.
    if (t_.gm_sigma != 0.0)
      b_ = phi_ * b_ + gm_q_ * rng_.normal();
    if (t_.walk_density != 0.0)
      r_ += t_.walk_density * std::sqrt(h_) * rng_.normal();
    return v;
  }
  double constant() const { return c_; }

 private:
  NoiseTerms t_;
  double h_ = 1.0;
  NoiseStream rng_;
  double phi_ = 0.0, gm_q_ = 0.0;
  double c_ = 0.0, b_ = 0.0, r_ = 0.0;
};

}  // namespace fai
