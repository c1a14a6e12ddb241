#include "radreg/engine/statistics.hpp"

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <string>

#include "radreg/engine/error.hpp"

namespace radreg {

double nees(const VecX& error, const MatX& covariance) {
  if (error.size() != covariance.rows() || covariance.rows() != covariance.cols())
    throw InputError("covariance", "must be square and match the error's size " +
                                       std::to_string(error.size()) + ", got " +
                                       std::to_string(covariance.rows()) + " x " +
                                       std::to_string(covariance.cols()));
  Eigen::LDLT<MatX> ldlt(covariance);
  return error.dot(ldlt.solve(error));
}

Interval meanNeesInterval(int dof, int runs, double confidence) {
  if (dof <= 0) throw InputError("dof", "must be > 0, got " + std::to_string(dof));
  if (runs <= 0) throw InputError("runs", "must be > 0, got " + std::to_string(runs));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("confidence", "must be in (0, 1), got " + std::to_string(confidence));
  boost::math::chi_squared dist(static_cast<double>(dof) * runs);
  const double tail = 0.5 * (1.0 - confidence);
  return {boost::math::quantile(dist, tail) / runs, boost::math::quantile(dist, 1.0 - tail) / runs};
}

}  // namespace radreg
