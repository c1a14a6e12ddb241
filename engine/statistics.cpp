#include "radreg/engine/statistics.hpp"

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <cassert>

namespace radreg {

double nees(const VecX& error, const MatX& covariance) {
  assert(error.size() == covariance.rows());
  Eigen::LDLT<MatX> ldlt(covariance);
  return error.dot(ldlt.solve(error));
}

Interval meanNeesInterval(int dof, int runs, double confidence) {
  assert(dof > 0 && runs > 0 && confidence > 0.0 && confidence < 1.0);
  boost::math::chi_squared dist(static_cast<double>(dof) * runs);
  const double tail = 0.5 * (1.0 - confidence);
  return {boost::math::quantile(dist, tail) / runs, boost::math::quantile(dist, 1.0 - tail) / runs};
}

}  // namespace radreg
