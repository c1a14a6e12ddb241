#include "radreg/engine/bounds.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {
namespace {

// Polar-space Jacobians of one true observation: d(y)/d(p) and d(y)/d(b), with the inverse
// noise covariance. Gaussian polar noise makes these give the exact Fisher information.
struct ObsJacobians {
  Mat3 J_y_p;
  Mat3B J_y_b;
  Mat3 Sinv;
  /// d(y)/d(the atmosphere block) for a 2-D radar's report when the network estimates its
  /// atmosphere (zero otherwise): its pressure altitude moves by -(dh/datm) / (dh/dthird)
  /// (eq. 41).
  Mat3B J_y_a = Mat3B::Zero();
};

// `moving`: the target's velocity is a parameter (the dynamic bound), so a time offset is seen.
ObsJacobians observationJacobians(const RadarSite& site, const TruthSample& s,
                                  const BiasModel& model, bool moving) {
  ObsJacobians o;
  Mat3 J_polar_p;
  const Vec3 polar =
      polarFromCommon(site, measuredPosition(s.position, s.velocity, s.time_offset_s), &J_polar_p);
  // For the models here d(measured)/d(true polar) is the identity; d(measured)/d(b) is the
  // model's own Jacobian, evaluated at zero polar bias (the bound is local; the columns do
  // not depend on it), and the time offset's column -J v (eq. 4c).
  model.distort(polar, BiasVec::Zero(), &o.J_y_b);
  if (moving) o.J_y_b.col(kTimeOffset) = -J_polar_p * s.velocity;
  o.J_y_p = J_polar_p;
  o.Sinv = site.sigma.cwiseProduct(site.sigma).cwiseInverse().asDiagonal();
  if (site.flight_level) {
    double dh = 1.0;
    AtmosphereRow dh_da;
    (void)reportHeight(site, polar[kHeight], AtmosphereVec::Zero(), &dh, &dh_da);
    o.J_y_a(kHeight, kQnhSlot) = -dh_da[kQnh] / dh;
    o.J_y_a(kHeight, kTemperatureSlot) = -dh_da[kTemperatureDeviation] / dh;
  }
  return o;
}

// Accumulates, for one group of observations, the joint information over [theta; b] with
// theta of size P (3 for position, 6 for position and velocity), then adds the Schur
// complement of theta into `info`.
template <int P>
void addSchurComplement(const std::vector<RadarSite>& sites, const std::vector<TruthSample>& group,
                        double t_ref, const BiasModel& model, BiasInformation& info) {
  using MatP = Eigen::Matrix<double, P, P>;
  using Mat3P = Eigen::Matrix<double, 3, P>;
  const int n = info.dim();
  MatP F_tt = MatP::Zero();
  MatX F_tb = MatX::Zero(P, n);
  MatX F_bb = MatX::Zero(n, n);
  const RadarIndex atm = atmosphereIndex(sites);
  for (const TruthSample& s : group) {
    if (s.radar == kReferenceSample) {  // position observed directly: no bias part
      Mat3P G_t;
      G_t.template leftCols<3>() = Mat3::Identity();
      if constexpr (P == 6) G_t.template rightCols<3>() = Mat3::Identity() * (s.time_s - t_ref);
      F_tt += s.weight / (s.sigma_m * s.sigma_m) * G_t.transpose() * G_t;
      continue;
    }
    ObsJacobians o = observationJacobians(sites[s.radar], s, model, P == 6);
    o.Sinv *= s.weight;
    Mat3P G_t;
    G_t.template leftCols<3>() = o.J_y_p;
    // Measured time_offset_s before the stamp (eq. 4c).
    if constexpr (P == 6)
      G_t.template rightCols<3>() = o.J_y_p * (s.time_s - s.time_offset_s - t_ref);
    const int off = biasOffset(s.radar);
    F_tt += G_t.transpose() * o.Sinv * G_t;
    F_tb.middleCols<kBiasDim>(off) += G_t.transpose() * o.Sinv * o.J_y_b;
    F_bb.block<kBiasDim, kBiasDim>(off, off) += o.J_y_b.transpose() * o.Sinv * o.J_y_b;
    if (atm >= 0 && sites[s.radar].flight_level) {  // the atmosphere block beside it
      const int oa = biasOffset(atm);
      F_tb.middleCols<kBiasDim>(oa) += G_t.transpose() * o.Sinv * o.J_y_a;
      const MatB cross = o.J_y_b.transpose() * o.Sinv * o.J_y_a;
      F_bb.block<kBiasDim, kBiasDim>(off, oa) += cross;
      F_bb.block<kBiasDim, kBiasDim>(oa, off) += cross.transpose();
      F_bb.block<kBiasDim, kBiasDim>(oa, oa) += o.J_y_a.transpose() * o.Sinv * o.J_y_a;
    }
  }
  Eigen::LDLT<MatP> ldlt(F_tt);
  info.Y += F_bb - F_tb.transpose() * ldlt.solve(F_tb);
  info.measurements += static_cast<std::int64_t>(group.size());
}

// The posterior bound of a manoeuvring target: the information filter over [x; b] run on the
// true positions with the true process noise; its Schur complement of the final state is the
// target's information on the biases (eqs. 17-20).
void addPosteriorInformation(const std::vector<RadarSite>& sites, const TruthTrack& track,
                             const BiasModel& model, BiasInformation& info) {
  std::vector<TruthSample> samples = track.samples;
  std::stable_sort(samples.begin(), samples.end(),
                   [](const TruthSample& x, const TruthSample& y) { return x.time_s < y.time_s; });
  TargetInformation f(samples.front().time_s);
  const RadarIndex atm = atmosphereIndex(sites);
  for (const TruthSample& s : samples) {
    f.predictTo(s.time_s, track.process_noise.over(f.time(), s.time_s));
    if (s.radar == kReferenceSample) {
      f.addPositionObservation(s.position, s.sigma_m / std::sqrt(s.weight));
      continue;
    }
    ObsJacobians o = observationJacobians(sites[s.radar], s, model, true);
    o.Sinv *= s.weight;
    const int slot = f.slot(s.radar);
    if (atm >= 0 && sites[s.radar].flight_level) {
      const int atm_slot = f.slot(atm);  // the last: adding it moves no other slot
      f.addRadarObservation(slot, atm_slot, o.J_y_p, o.J_y_b, o.J_y_a, o.Sinv, Vec3::Zero(),
                            s.time_offset_s);
      continue;
    }
    f.addRadarObservation(slot, o.J_y_p, o.J_y_b, o.Sinv, Vec3::Zero(), s.time_offset_s);
  }
  mergeLocal(f.marginal(), info);
}

}  // namespace

BiasInformation staticCrlbInformation(const std::vector<RadarSite>& sites,
                                      const std::vector<TruthTrack>& tracks,
                                      const BiasModel& model) {
  BiasInformation info(static_cast<int>(sites.size()));
  std::vector<TruthSample> group;
  for (const TruthTrack& track : tracks) {
    std::vector<TruthSample> samples = track.samples;
    std::stable_sort(
        samples.begin(), samples.end(),
        [](const TruthSample& x, const TruthSample& y) { return x.time_s < y.time_s; });
    for (std::size_t i = 0; i < samples.size();) {
      std::size_t j = i;
      while (j < samples.size() && samples[j].time_s == samples[i].time_s) ++j;
      // A target-scan seen by one radar carries no information on the biases (eq. 10),
      // unless the target also reports its own position.
      if (j - i >= 2) {
        group.assign(samples.begin() + static_cast<std::ptrdiff_t>(i),
                     samples.begin() + static_cast<std::ptrdiff_t>(j));
        addSchurComplement<3>(sites, group, 0.0, model, info);
      }
      i = j;
    }
  }
  return info;
}

BiasInformation dynamicCrlbInformation(const std::vector<RadarSite>& sites,
                                       const std::vector<TruthTrack>& tracks,
                                       const BiasModel& model) {
  BiasInformation info(static_cast<int>(sites.size()));
  for (const TruthTrack& track : tracks) {
    if (track.samples.size() < 3) continue;  // fewer polar triples than motion parameters
    if (!track.process_noise.isZero()) {
      addPosteriorInformation(sites, track, model, info);
      continue;
    }
    double t_ref = 0.0;
    for (const TruthSample& s : track.samples) t_ref += s.time_s;
    t_ref /= static_cast<double>(track.samples.size());  // centred time: better conditioned
    addSchurComplement<6>(sites, track.samples, t_ref, model, info);
  }
  return info;
}

}  // namespace radreg
