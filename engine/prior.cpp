#include "radreg/engine/prior.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {
namespace {

std::string show(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// A bias mean must be a bias: finite, angles as reported (azimuth in (-pi, pi], elevation
// inside (-pi/2, pi/2)).
// `elevation`: the third component is an elevation (false: a height, or not known).
void checkMean(const std::string& field, int component, double v, bool elevation = true,
               std::string_view name = {}) {
  const std::string f =
      field + "." + std::string(name.empty() ? biasComponentName(component) : name);
  if (!std::isfinite(v)) throw InputError(f, "must be finite, got " + show(v));
  if (component == kAzimuth && !(v > -kPi && v <= kPi))
    throw InputError(f, "must be an angle in (-pi, pi] rad, got " + show(v));
  if (component == kElevation && elevation && !(std::abs(v) < kPi / 2))
    throw InputError(f, "must be inside (-pi/2, pi/2) rad, got " + show(v));
  if (component == kRangeGain && !(std::abs(v) < kMaxRangeGain))
    throw InputError(f, "must be a range gain inside (-0.1, 0.1), got " + show(v));
  if (component == kTimeOffset && !(std::abs(v) < kMaxTimeOffsetS))
    throw InputError(f, "must be a time offset inside (-10, 10) s, got " + show(v));
}

}  // namespace

void validatePriors(const std::vector<RadarPrior>& priors, std::size_t num_radars,
                    const std::vector<RadarSite>* sites) {
  if (!priors.empty() && priors.size() != num_radars)
    throw InputError("priors", "must have one entry per radar (" + std::to_string(num_radars) +
                                   "), got " + std::to_string(priors.size()));
  for (std::size_t i = 0; i < priors.size(); ++i) {
    const std::string field = "radars[" + std::to_string(i) + "]";
    if (priors[i].reference && priors[i].sigma)
      throw InputError(field,
                       "a reference radar is known to be bias-free; it cannot also have "
                       "prior_sigma (give one or the other)");
    if (!priors[i].sigma && !priors[i].mean.isZero(0.0))
      throw InputError(field + ".prior_mean", "needs prior_sigma (how well the mean is known)");
    const RadarSite* site = sites && i < sites->size() ? &(*sites)[i] : nullptr;
    const bool elevation = !site || site->measures == Measures::kRangeAzimuthElevation;
    auto name = [&](int k) { return site ? biasComponentName(*site, k) : biasComponentName(k); };
    if (priors[i].sigma) {
      for (int k = 0; k < kBiasDim; ++k) {
        const double v = (*priors[i].sigma)[k];
        if (!(v > 0.0))  // infinity: no prior on this component
          throw InputError(field + ".prior_sigma." + std::string(name(k)),
                           "must be positive, got " + show(v));
        // Far below the sensor's own scale (eq. 8) a prior is no longer a prior but a fixed
        // value, and its information swamps the data's beyond what the solver can resolve.
        if (site && v < kMinPriorSigmaOverScale * biasScale(*site)[k])
          throw InputError(field + ".prior_sigma." + std::string(name(k)),
                           "is " + show(v) + ", below " + show(kMinPriorSigmaOverScale) +
                               " of the radar's own scale (" + show(biasScale(*site)[k]) +
                               "): a component known that well is not estimated (leave it out "
                               "of `estimate`, or make the radar a reference)");
        checkMean(field + ".prior_mean", k, priors[i].mean[k], elevation, name(k));
      }
    }
    for (int k = 0; k < kBiasDim; ++k)
      if (!priors[i].estimate[static_cast<std::size_t>(k)] && priors[i].mean[k] != 0.0)
        throw InputError(field + ".prior_mean." + std::string(name(k)),
                         "is " + show(priors[i].mean[k]) +
                             " but the component is not estimated (known to be zero)");
  }
}

void BiasPrior::validate(int dim) const {
  if (empty()) {
    if (information.size() != 0)
      throw InputError("prior.mean", "is empty but the prior has an information matrix");
    return;
  }
  if (mean.size() != dim)
    throw InputError("prior.mean", "must have " + std::to_string(dim) + " values (" +
                                       std::to_string(kBiasDim) + " per radar), got " +
                                       std::to_string(mean.size()));
  if (information.rows() != dim || information.cols() != dim)
    throw InputError("prior.information", "must be " + std::to_string(dim) + " x " +
                                              std::to_string(dim) + ", got " +
                                              std::to_string(information.rows()) + " x " +
                                              std::to_string(information.cols()));
  for (int i = 0; i < dim; ++i)
    checkMean("prior.mean[" + std::to_string(i / kBiasDim) + "]", i % kBiasDim, mean[i]);
  if (!information.allFinite()) throw InputError("prior.information", "must be finite");
  checkSymmetric("prior.information", information);
  if (information.cwiseAbs().maxCoeff() > 0.0) {
    const Eigen::SelfAdjointEigenSolver<MatX> es(information, Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() < -1e-9 * es.eigenvalues().cwiseAbs().maxCoeff())
      throw InputError("prior.information", "must be positive semi-definite, has eigenvalue " +
                                                show(es.eigenvalues().minCoeff()));
  }
}

BiasPrior BiasPrior::fromCovariance(const VecX& mean, const MatX& covariance) {
  if (covariance.rows() != mean.size() || covariance.cols() != mean.size())
    throw InputError("prior.covariance", "must be " + std::to_string(mean.size()) + " x " +
                                             std::to_string(mean.size()));
  if (!covariance.allFinite()) throw InputError("prior.covariance", "must be finite");
  const Eigen::LLT<MatX> llt(covariance);
  if (llt.info() != Eigen::Success || (covariance - covariance.transpose()).cwiseAbs().maxCoeff() >
                                          1e-9 * covariance.cwiseAbs().maxCoeff())
    throw InputError("prior.covariance", "must be symmetric positive definite");
  BiasPrior p;
  p.mean = mean;
  p.information = llt.solve(MatX::Identity(mean.size(), mean.size()));
  p.information = 0.5 * (p.information + p.information.transpose()).eval();
  return p;
}

VecX priorInformation(const std::vector<RadarPrior>& priors, int dim) {
  VecX out = VecX::Zero(dim);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].sigma)
      out.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(r))) =
          priors[r].sigma->cwiseAbs2().cwiseInverse();
  return out;
}

BiasInformation priorTerm(const std::vector<RadarPrior>& priors, const BiasPrior& network,
                          int dim) {
  SparsePriorTerm sparse = sparsePriorTerm(priors, network, dim);
  BiasInformation out(dim / kBiasDim);
  for (const auto& t : sparse.Y) out.Y(t.row(), t.col()) += t.value();
  out.y = std::move(sparse.y);
  return out;
}

SparsePriorTerm sparsePriorTerm(const std::vector<RadarPrior>& priors, const BiasPrior& network,
                                int dim) {
  SparsePriorTerm out;
  const VecX d = priorInformation(priors, dim);
  for (int i = 0; i < dim; ++i)
    if (d[i] != 0.0) out.Y.emplace_back(i, i, d[i]);
  out.y = VecX::Zero(dim);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].sigma) {
      const int o = biasOffset(static_cast<RadarIndex>(r));
      out.y.segment<kBiasDim>(o) = d.segment<kBiasDim>(o).cwiseProduct(priors[r].mean);
    }
  if (!network.empty()) {
    for (int j = 0; j < dim; ++j)
      for (int i = 0; i < dim; ++i)
        if (network.information(i, j) != 0.0) out.Y.emplace_back(i, j, network.information(i, j));
    out.y += network.information * network.mean;
  }
  return out;
}

bool hasGeneralPrior(const std::vector<RadarPrior>& priors, const BiasPrior& network) {
  if (!network.empty()) return true;
  for (const RadarPrior& p : priors)
    if (!p.mean.isZero(0.0)) return true;
  return false;
}

namespace {

std::vector<bool> maskOf(const std::vector<RadarPrior>& priors, int dim, bool with_references) {
  std::vector<bool> out(static_cast<std::size_t>(dim), false);
  const RadarPrior none;
  for (int r = 0; r < dim / kBiasDim; ++r) {
    const RadarPrior& p = static_cast<std::size_t>(r) < priors.size() ? priors[r] : none;
    for (int k = 0; k < kBiasDim; ++k)
      if ((with_references && p.reference) || !p.estimate[static_cast<std::size_t>(k)])
        out[biasOffset(r) + k] = true;
  }
  return out;
}

}  // namespace

std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim) {
  return maskOf(priors, dim, true);
}

std::vector<bool> unestimatedMask(const std::vector<RadarPrior>& priors, int dim) {
  return maskOf(priors, dim, false);
}

}  // namespace radreg
