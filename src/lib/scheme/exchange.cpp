#include "free_azimuth_ins/scheme/exchange.h"

namespace fai {

const char* exchangeOrderName(ExchangeOrder o) {
  switch (o) {
    case ExchangeOrder::kZeroOrderHold:
      return "zero_order_hold";
    case ExchangeOrder::kFirstOrderHold:
      return "first_order_hold";
    case ExchangeOrder::kStepPolynomial:
      return "step_polynomial";
  }
  return "?";
}

bool exchangeOrderFromInt(long long value, ExchangeOrder* out) {
  switch (value) {
    case 0:
      *out = ExchangeOrder::kZeroOrderHold;
      return true;
    case 1:
      *out = ExchangeOrder::kFirstOrderHold;
      return true;
    case 3:
      *out = ExchangeOrder::kStepPolynomial;
      return true;
    default:
      return false;
  }
}

}  // namespace fai
