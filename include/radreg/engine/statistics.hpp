// Consistency statistics of an estimator: NEES and its chi-square interval (docs/model.md, eq. 12).
#pragma once

#include "radreg/engine/types.hpp"

namespace radreg {

/// Normalised estimation error squared e' P^-1 e, using the pseudo-inverse of P on its range
/// (components with infinite or zero variance are left out by the caller).
double nees(const VecX& error, const MatX& covariance);

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
};

/// Two-sided `confidence` interval for the mean of `runs` independent chi-square(dof) values:
/// chi2(runs * dof) quantiles divided by `runs` (eq. 12).
Interval meanNeesInterval(int dof, int runs, double confidence = 0.95);

}  // namespace radreg
