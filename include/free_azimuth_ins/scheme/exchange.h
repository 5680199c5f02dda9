// What a block of the scheme hands on over a loop step: its step polynomial (step_poly.h), or,
// for comparison, what a zero- or first-order hold would hand on instead. Every block applies
// its order to its own output, once, so the library's loop, the composed suite and separate
// processes all carry the same numbers: the order is part of the block, not of the transport.
#pragma once

#include <string>

#include "free_azimuth_ins/math/step_poly.h"

namespace fai {

enum class ExchangeOrder {
  kZeroOrderHold = 0,   // the value at t_k held over the step (first-order error in h)
  kFirstOrderHold = 1,  // value and rate at t_k
  kStepPolynomial = 3,  // the block's full polynomial (default): exact step integrals
};
// 0, 1 or 3 (the scenario key exchange_order); false for anything else.
bool exchangeOrderFromInt(long long value, ExchangeOrder* out);

template <int Dim>
StepPoly<Dim> handOn(const StepPoly<Dim>& p, ExchangeOrder order) {
  return p.degraded(static_cast<int>(order));
}

// The order each block hands on at: one scenario-wide order, or (exchange_moments_only) only
// the integrators' moments degraded, the zero-order-hold check of model.md.
struct Exchange {
  ExchangeOrder truth = ExchangeOrder::kStepPolynomial;      // vehicle_motion
  ExchangeOrder platform = ExchangeOrder::kStepPolynomial;   // gyro_platform
  ExchangeOrder pendulums = ExchangeOrder::kStepPolynomial;  // pendulum_sensors
  ExchangeOrder moments = ExchangeOrder::kStepPolynomial;    // correction_integrators
  static Exchange uniform(ExchangeOrder o) { return Exchange{o, o, o, o}; }
  static Exchange momentsOnly(ExchangeOrder o) {
    Exchange e;
    e.moments = o;
    return e;
  }
};

}  // namespace fai
