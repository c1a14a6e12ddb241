#include "radreg/engine/divergence.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <sstream>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg {

void DivergenceOptions::validate() const {
  const auto bad = [](const char* field, double v, const char* rule) {
    std::ostringstream os;
    os << "must be " << rule << ", got " << v;
    throw InputError(std::string("divergence.") + field, os.str());
  };
  if (!(max_step_sigmas > 0.0)) bad("max_step_sigmas", max_step_sigmas, "> 0");
  if (!(residual_alpha >= 0.0 && residual_alpha < 1.0))
    bad("residual_alpha", residual_alpha, "in [0, 1)");
  if (!(recovery_factor >= 1.0 && std::isfinite(recovery_factor)))
    bad("recovery_factor", recovery_factor, "finite and >= 1");
}

DivergenceGuard::DivergenceGuard(DivergenceOptions options) : options_(options) {
  options_.validate();
}

namespace {

// Why `chi2` fails eq. 33b's test at (dof, alpha), or empty; dof > 0 and alpha > 0.
std::string residualReason(double chi2, double dof, double alpha) {
  std::ostringstream why;
  if (!std::isfinite(chi2)) {
    why << "residual chi-square not finite";
    return why.str();
  }
  const boost::math::chi_squared d(dof);
  const double limit = boost::math::quantile(boost::math::complement(d, alpha));
  if (chi2 > limit)
    why << "residual chi-square " << chi2 << " for " << dof << " dof (limit " << limit << ")";
  return why.str();
}

}  // namespace

void ResidualTestOptions::validate() const {
  if (!(alpha >= 0.0 && alpha < 1.0))
    throw InputError("residuals.alpha", "must be in [0, 1), got " + std::to_string(alpha));
  if (!(max_variance_factor > 1.0))
    throw InputError("residuals.max_variance_factor",
                     "must be > 1 (+inf: off), got " + std::to_string(max_variance_factor));
}

std::string residualTest(BiasEstimate& estimate, double chi2, double dof,
                         const ResidualTestOptions& options) {
  if (!(dof > 0.0) || std::isnan(chi2)) return {};
  std::string why;
  if (options.alpha > 0.0) why = residualReason(chi2, dof, options.alpha);
  if (why.empty() && !(chi2 / dof <= options.max_variance_factor)) {
    // Eq. 33d: the misfit's size, whatever its spread.
    std::ostringstream os;
    os << "residual chi-square " << chi2 << " for " << dof << " dof, a variance factor of "
       << chi2 / dof << " (at most " << options.max_variance_factor << ")";
    why = os.str();
  }
  if (!why.empty()) markDiverged(estimate);
  return why;
}

void markDiverged(BiasEstimate& estimate) {
  estimate.status = SolveStatus::kDiverged;
  estimate.applied.assign(estimate.applied.size(), false);
}

bool DivergenceGuard::check(BiasEstimate& e, double chi2, double dof,
                            const std::vector<RadarSite>* sites) {
  const int n = static_cast<int>(e.mean.size());
  state_.reason.clear();
  std::ostringstream why;
  // Eq. 33a: the step from the last estimate, in the last estimate's sigmas.
  if (state_.last_mean.size() == n) {
    double worst = 0.0;
    int at = -1;
    for (int i = 0; i < n; ++i) {
      const double s0 = state_.last_sigma[i];
      if (!e.observable[static_cast<std::size_t>(i)] || !(s0 > 0.0)) continue;
      double d = e.mean[i] - state_.last_mean[i];
      if (i % kBiasDim == kAzimuth) d = wrapAngle(d);
      const double z = std::abs(d) / s0;
      if (z > worst) {
        worst = z;
        at = i;
      }
    }
    if (worst > options_.max_step_sigmas) {
      ++state_.step_alarms;
      state_.hold_sigma = state_.last_sigma;
      const auto r = static_cast<std::size_t>(at / kBiasDim);
      if (sites && r < sites->size())
        why << (*sites)[r].id << "'s " << biasComponentName((*sites)[r], at % kBiasDim);
      else
        why << "radar " << r << "'s " << biasComponentName(at % kBiasDim);
      why << " moved " << worst << " of its sigmas in one update";
    }
  }
  state_.last_mean = e.mean;
  state_.last_sigma = e.sigma;
  for (int i = 0; i < n; ++i)
    if (!e.observable[static_cast<std::size_t>(i)] || !std::isfinite(e.sigma[i]))
      state_.last_sigma[i] = 0.0;
  // The hold after a jump ends once every component known at the alarm is known
  // recovery_factor times better.
  if (state_.hold_sigma.size() == n) {
    bool recovered = true;
    for (int i = 0; i < n && recovered; ++i) {
      if (!(state_.hold_sigma[i] > 0.0)) continue;
      recovered = e.observable[static_cast<std::size_t>(i)] &&
                  e.sigma[i] * std::sqrt(options_.recovery_factor) <= state_.hold_sigma[i];
    }
    if (recovered) {
      state_.hold_sigma.resize(0);
    } else if (why.tellp() == 0) {
      why << "held after a jump until its information has grown " << options_.recovery_factor
          << " times";
    }
  }
  // Eq. 33b: the residuals at the estimate (a NaN chi-square is an alarm here: the dynamic
  // estimator's cost is always known).
  if (dof > 0.0 && options_.residual_alpha > 0.0) {
    const std::string residuals = residualReason(chi2, dof, options_.residual_alpha);
    if (!residuals.empty()) {
      ++state_.residual_alarms;
      if (why.tellp() != 0) why << "; ";
      why << residuals;
    }
  }
  state_.reason = why.str();
  if (state_.reason.empty()) return false;
  markDiverged(e);
  return true;
}

void DivergenceGuard::restore(const DivergenceState& s, int dim) {
  if (s.step_alarms < 0 || s.residual_alarms < 0)
    throw InputError("divergence.step_alarms", "counts must be >= 0");
  const auto sized = [dim](const VecX& v) { return v.size() == 0 || v.size() == dim; };
  if (!sized(s.hold_sigma) || !sized(s.last_mean) || !sized(s.last_sigma) ||
      s.last_mean.size() != s.last_sigma.size())
    throw InputError("divergence",
                     "vectors must be empty or have " + std::to_string(dim) + " components");
  if (!s.last_mean.allFinite()) throw InputError("divergence.last_mean", "must be finite");
  for (const VecX* v : {&s.hold_sigma, &s.last_sigma})
    for (int i = 0; i < v->size(); ++i)
      if (!(std::isfinite((*v)[i]) && (*v)[i] >= 0.0))
        throw InputError("divergence.last_sigma", "sigmas must be finite and >= 0");
  state_ = s;
}

}  // namespace radreg
