#include "free_azimuth_ins/scheme/exchange.h"

namespace fai {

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
