// The dynamic estimator's options, and a scan's reports grouped by target, linearised and fused
// (docs/model.md sec. 12).
#include "radreg/engine/dynamic_estimator.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "detail/position_fusion.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {

// ---------------------------------------------------------------------------------------------
// Options and consistency

void DynamicOptions::validate(std::size_t num_radars) const {
  auto bad = [](const std::string& field, double v, const char* what) {
    std::ostringstream os;
    os << what << ", got " << v;
    throw InputError(field, os.str());
  };
  process_noise.validate();
  if (!(relinearize_step > 0.0)) bad("relinearize_step", relinearize_step, "must be > 0");
  if (max_iterations < 0) bad("max_iterations", max_iterations, "must be >= 0");
  if (!(consistency_alpha > 0.0 && consistency_alpha < 1.0))
    bad("consistency_alpha", consistency_alpha, "must be in (0, 1)");
  if (!(retire_after_s > 0.0)) bad("retire_after_s", retire_after_s, "must be > 0");
  if (max_open_targets < 1)
    bad("max_open_targets", static_cast<double>(max_open_targets), "must be >= 1");
  observability.validate();
  divergence.validate();
  validatePriors(priors, num_radars);
  prior.validate(kBiasDim * static_cast<int>(num_radars));
  if (earth_centre_m && !earth_centre_m->allFinite())
    throw InputError("earth_centre_m", "must be finite");
}

std::string MotionConsistency::briefReport() const {
  std::ostringstream os;
  os << "motion model " << (flagged ? "REJECTED" : "consistent") << ": chi2 " << chi2 << " on "
     << dof << " dof, p " << p_value << " (alpha " << alpha << "); " << targets_flagged << " of "
     << targets << " targets fail alone";
  return os.str();
}

std::vector<TargetObservations> groupByTarget(const Scan& scan, const std::vector<RadarSite>& sites,
                                              IntakeCounts& intake) {
  const std::size_t nr = scan.reports.size();
  intake.received += static_cast<std::int64_t>(nr);
  std::vector<const Report*> keep;
  keep.reserve(nr);
  for (const Report& r : scan.reports) {
    if (const ReportFault f = checkReport(r, sites); f != ReportFault::kNone)
      intake.reject(f);
    else
      keep.push_back(&r);
  }
  std::stable_sort(keep.begin(), keep.end(), [](const Report* a, const Report* b) {
    return a->target != b->target ? a->target < b->target : a->radar < b->radar;
  });
  std::vector<const ReferenceReport*> refs;
  intake.references_received += static_cast<std::int64_t>(scan.references.size());
  for (const ReferenceReport& r : scan.references) {
    if (r.position.allFinite() && r.sigma_m > 0.0)
      refs.push_back(&r);
    else
      ++intake.references_rejected_invalid;
  }
  std::stable_sort(
      refs.begin(), refs.end(),
      [](const ReferenceReport* a, const ReferenceReport* b) { return a->target < b->target; });
  std::vector<TargetObservations> out;
  constexpr std::uint64_t kEnd = std::numeric_limits<std::uint64_t>::max();
  std::size_t i = 0, j = 0;
  while (i < keep.size() || j < refs.size()) {
    TargetObservations o;
    o.target = std::min(i < keep.size() ? keep[i]->target : kEnd,
                        j < refs.size() ? refs[j]->target : kEnd);
    for (; i < keep.size() && keep[i]->target == o.target; ++i) {
      if (!o.reports.empty() && o.reports.back()->radar == keep[i]->radar) {
        ++intake.rejected_duplicate;  // a second report of one radar for one target
        continue;
      }
      o.reports.push_back(keep[i]);
      ++intake.used;
    }
    for (; j < refs.size() && refs[j]->target == o.target; ++j) {
      if (o.reference) {
        ++intake.references_rejected_duplicate;
        continue;
      }
      o.reference = refs[j];
      ++intake.references_used;
    }
    out.push_back(std::move(o));
  }
  return out;
}

LinearizedReport linearizeReport(const RadarSite& s, const BiasModel& model, const Vec3& polar,
                                 double extra_var, const Vec6& x0, const BiasVec& b0) {
  LinearizedReport l;
  const Vec3 p0 = x0.segment<3>(kPos), v0 = x0.segment<3>(kVel);
  l.tau = b0[kTimeOffset];
  // Eq. 4c: the radar measured the target where it was tau before the stamp.
  Mat3 J_polar_p, J_y_polar;
  const Vec3 polar0 = polarFromCommon(s, measuredPosition(p0, v0, l.tau), &J_polar_p);
  const Vec3 predicted = model.distort(polar0, b0, &l.J_y_b, &J_y_polar);
  l.J_y_p = J_y_polar * J_polar_p;
  l.J_y_b.col(kTimeOffset) = -l.J_y_p * v0;
  Vec3 res = polar - predicted;
  res[kAzimuth] = wrapAngle(res[kAzimuth]);
  // Absolute form (eq. 19): y~ = res + H_x x0 + H_b b0 = H_x x + H_b b + w, with
  // H_x x = J_y_p (p - tau v).
  l.y = res + l.J_y_p * measuredPosition(p0, v0, l.tau) + l.J_y_b * b0;
  l.W = s.sigma.cwiseAbs2().cwiseInverse().asDiagonal();
  if (extra_var > 0.0) {
    // A time-aligned track report's extra ENU noise, carried into polar.
    Mat3 R = s.sigma.cwiseAbs2().asDiagonal();
    R += extra_var * l.J_y_p * l.J_y_p.transpose();
    l.W = R.inverse();
  }
  return l;
}

void checkScanTime(double time_s, double& last_time_s) {
  if (!std::isfinite(time_s)) throw InputError("scan.time_s", "must be finite");
  if (time_s < last_time_s) {
    std::ostringstream os;
    os << "scans must come in time order (the motion model runs forward): " << time_s << " s after "
       << last_time_s << " s";
    throw InputError("scan.time_s", os.str());
  }
  last_time_s = time_s;
}

Vec3 fusedPosition(const std::vector<RadarSite>& sites, const BiasModel& model,
                   const TargetObservations& obs, const VecX& b, Mat3* covariance) {
  detail::PositionFusion f;
  for (const Report* r : obs.reports)
    f.addRadar(sites[static_cast<std::size_t>(r->radar)], model, r->polar,
               b.segment<kBiasDim>(biasOffset(r->radar)), r->extra_sigma_m * r->extra_sigma_m);
  if (obs.reference)
    f.addPosition(obs.reference->position, obs.reference->sigma_m * obs.reference->sigma_m);
  if (covariance) *covariance = f.W_sum.inverse();
  return f.solve();
}

}  // namespace radreg
