#include "radreg/association/front_end.hpp"

#include "detail/track_groups.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "radreg/association/assignment.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg::association {

using detail::findRoot;
using detail::joinWithoutConflict;
using detail::largestEigenvalueBound;

AssociationFrontEnd::AssociationFrontEnd(std::vector<RadarSite> sites,
                                         std::shared_ptr<const BiasModel> model,
                                         AssociationOptions options,
                                         std::shared_ptr<const TrackIdentity> identity)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      options_(options),
      identity_(std::move(identity)) {
  validateSites(sites_);
  options_.validate();
  if (!model_) throw InputError("model", "a bias model is required");
  if (options_.mode == AssociationMode::kTruth && !identity_)
    throw InputError("association", "truth needs the tracks' labels (a TrackIdentity)");
  tracks_.resize(sites_.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  last_batch_s_.assign(sites_.size(), -kInf);
  period_s_.assign(sites_.size(), kInf);
  const int n = kBiasDim * static_cast<int>(sites_.size());
  if (options_.prior_mean.size() != 0 && options_.prior_mean.size() != n)
    throw InputError("prior_mean", "must have " + std::to_string(kBiasDim) + " values per radar (" +
                                       std::to_string(n) + "), got " +
                                       std::to_string(options_.prior_mean.size()));
  if (!options_.prior_mean.allFinite()) throw InputError("prior_mean", "must be finite");
  b0_ = options_.prior_mean.size() == n ? options_.prior_mean : VecX::Zero(n);
  atm_ = atmosphereIndex(sites_);
  sigma0_.resize(n);
  std::vector<bool> by_site;
  for (RadarIndex r = 0; r < static_cast<RadarIndex>(sites_.size()); ++r) {
    const BiasMask e = defaultEstimate(sites_[r].measures);
    for (int k = 0; k < kBiasDim; ++k) {
      by_site.push_back(!e[static_cast<std::size_t>(k)] || k == kTimeOffset);
      sigma0_[biasOffset(r) + k] = options_.initial_bias_sigma[k];
    }
  }
  if (atm_ >= 0) {
    sigma0_[biasOffset(atm_) + kQnhSlot] = options_.initial_atmosphere_sigma[kQnh];
    sigma0_[biasOffset(atm_) + kTemperatureSlot] =
        options_.initial_atmosphere_sigma[kTemperatureDeviation];
  }
  if (options_.fixed.empty()) options_.fixed = by_site;
  if (static_cast<int>(options_.fixed.size()) != n)
    throw InputError("fixed", "must have one flag per bias component (" + std::to_string(n) +
                                  "), got " + std::to_string(options_.fixed.size()));
  for (int i = 0; i < n; ++i)
    if (options_.fixed[static_cast<std::size_t>(i)]) b0_[i] = 0.0;
  restartFromPrior();
}

void AssociationFrontEnd::followAtmosphere() {
  if (current_.empty()) current_ = sites_;
  if (atm_ < 0) return;
  const AtmosphereVec a = atmosphereOf(b_hat_.segment<kBiasDim>(biasOffset(atm_)));
  for (std::size_t i = 0; i < sites_.size(); ++i) {
    if (!sites_[i].flight_level) continue;
    // Clamped to the weather's extremes: an early, poorly determined estimate must not make
    // the model invalid (Atmosphere::validate).
    const Atmosphere moved = sites_[i].atmosphere.shifted(a);
    Atmosphere& now = current_[i].atmosphere;
    now.qnh_hpa = std::clamp(moved.qnh_hpa, kMinQnhHpa, kMaxQnhHpa);
    now.temperature_offset_k =
        std::clamp(moved.temperature_offset_k, -kMaxTemperatureOffsetK, kMaxTemperatureOffsetK);
  }
}

void AssociationFrontEnd::restartFromPrior() {
  const int n = static_cast<int>(b0_.size());
  b_hat_ = b0_;
  P_b_ = MatX::Zero(n, n);
  for (int i = 0; i < n; ++i)
    if (!options_.fixed[static_cast<std::size_t>(i)]) P_b_(i, i) = sigma0_[i] * sigma0_[i];
  followAtmosphere();
}

void AssociationFrontEnd::updateBias(const BiasInformation& info) {
  if (options_.mode == AssociationMode::kNearest) return;  // bias-unaware by definition
  const int n = static_cast<int>(b_hat_.size());
  if (info.dim() != n)
    throw InputError("info", "information over " + std::to_string(info.numRadars()) +
                                 " radars, the front end has " + std::to_string(sites_.size()));
  if (restart_pending_) return;  // the diverged information must not come back
  // The initial uncertainty as a prior keeps the weak (gauge) directions at their wide prior
  // instead of infinite: the gates stay finite, and tighten as the data arrive.
  MatX Y = info.Y;
  VecX y = info.y;
  for (int i = 0; i < n; ++i) {
    if (options_.fixed[static_cast<std::size_t>(i)]) {  // known to be zero: decoupled, no spread
      Y.row(i).setZero();
      Y.col(i).setZero();
      Y(i, i) = 1.0;
      y[i] = 0.0;
      continue;
    }
    const double w = 1.0 / (sigma0_[i] * sigma0_[i]);
    Y(i, i) += w;
    y[i] += w * b0_[i];
  }
  const Eigen::LDLT<MatX> ldlt(Y);
  if (ldlt.info() != Eigen::Success) return;
  P_b_ = ldlt.solve(MatX::Identity(n, n));
  for (int i = 0; i < n; ++i)
    if (options_.fixed[static_cast<std::size_t>(i)]) P_b_(i, i) = 0.0;
  b_hat_ = P_b_ * y;
  followAtmosphere();
  if (!(options_.divergence_alpha > 0.0)) return;
  // docs/model.md eq. 21b: with a right prior and right associations the solution's departure from
  // the prior has a covariance below the prior's, so this statistic stays below chi-square.
  // Its degrees of freedom are the radar's estimated components (a fixed one stays at zero).
  Divergence worst;
  for (std::size_t r = 0; r < sites_.size(); ++r) {
    const int o = biasOffset(static_cast<RadarIndex>(r));
    int dof = 0;
    for (int k = 0; k < kBiasDim; ++k)
      dof += options_.fixed[static_cast<std::size_t>(o + k)] ? 0 : 1;
    if (dof == 0) continue;
    const double threshold = boost::math::quantile(
        boost::math::complement(boost::math::chi_squared(dof), options_.divergence_alpha));
    const BiasVec d = b_hat_.segment<kBiasDim>(o) - b0_.segment<kBiasDim>(o);
    const double q = d.cwiseQuotient(sigma0_.segment<kBiasDim>(o)).squaredNorm();
    // The worst radar relative to its own threshold.
    if (!(q / threshold <= worst.statistic / worst.threshold))
      worst = {last_time_, static_cast<RadarIndex>(r), q, threshold};
  }
  if (!(worst.statistic > worst.threshold)) return;
  divergences_.push_back(worst);
  links_.clear();
  restartFromPrior();
  restart_pending_ = true;
}

void AssociationFrontEnd::predict(const Track& t, double time_s, bool registered, Vec3& p, Mat3& P,
                                  Sensitivity& D) const {
  const double dt = time_s - t.latest.time_s;
  const Mat6& C = t.latest.covariance;
  p = t.latest.state.head<3>() + dt * t.latest.state.tail<3>();
  P = C.topLeftCorner<3, 3>() + dt * (C.topRightCorner<3, 3>() + C.bottomLeftCorner<3, 3>()) +
      dt * dt * C.bottomRightCorner<3, 3>() +
      options_.process_noise * std::abs(dt * dt * dt) / 3.0 * Mat3::Identity();
  D = Sensitivity{t.latest.radar};
  if (!registered) return;
  // The local tracker read flight levels in the site's atmosphere: its report is recovered
  // there, then compensated.
  p = compensate(t.latest.radar, polarFromCommon(sites_[t.latest.radar], p), nullptr, D);
}

Vec3 AssociationFrontEnd::compensate(RadarIndex r, const Vec3& polar, Mat3* J_p_polar,
                                     Sensitivity& D) const {
  const RadarSite& s = current_[r];
  Mat3B J_c_b;
  const Vec3 c = model_->correct(polar, b_hat_.segment<kBiasDim>(biasOffset(r)), &J_c_b);
  Mat3 J;
  const Vec3 p = commonFromPolar(s, c, &J);
  if (J_p_polar) *J_p_polar = J;
  D.radar = r;
  D.D = J * J_c_b;
  D.atm = atm_ >= 0 && s.flight_level;
  if (D.atm) {
    // docs/model.md eq. 41d: the atmosphere moves the height at a fixed pressure altitude, so
    // the point moves as it would for a third component of dh/da / (dh/dx).
    double J_h_x = 0.0;
    AtmosphereRow J_h_a;
    reportHeight(s, c[kElevation], AtmosphereVec::Zero(), &J_h_x, &J_h_a);
    D.D_atm.setZero();
    D.D_atm.col(kQnhSlot) = J.col(kElevation) * (J_h_a[kQnh] / J_h_x);
    D.D_atm.col(kTemperatureSlot) = J.col(kElevation) * (J_h_a[kTemperatureDeviation] / J_h_x);
  }
  return p;
}

Mat3 AssociationFrontEnd::biasSpread(const Sensitivity& a, const Sensitivity* b) const {
  // The compensation error of a (minus b's): a sum of blocks' errors, each mapped by its D.
  struct Term {
    int offset;
    const Mat3B* D;
    double sign;
  };
  std::array<Term, 4> terms;
  int n = 0;
  terms[n++] = {biasOffset(a.radar), &a.D, 1.0};
  if (a.atm) terms[n++] = {biasOffset(atm_), &a.D_atm, 1.0};
  if (b) {
    terms[n++] = {biasOffset(b->radar), &b->D, -1.0};
    if (b->atm) terms[n++] = {biasOffset(atm_), &b->D_atm, -1.0};
  }
  Mat3 S = Mat3::Zero();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      S += terms[i].sign * terms[j].sign * *terms[i].D *
           P_b_.block<kBiasDim, kBiasDim>(terms[i].offset, terms[j].offset) *
           terms[j].D->transpose();
  return S;
}

double AssociationFrontEnd::ageLimit(RadarIndex r, int missed_scans) const {
  return (missed_scans + 0.5) * period_s_[static_cast<std::size_t>(r)];
}

void AssociationFrontEnd::retire(Track& t) {
  if (t.used) return;
  if (t.partner)
    ++counts_.not_aligned;
  else
    ++counts_.unassociated;
  t.used = true;  // decided
}

std::uint64_t AssociationFrontEnd::labelOf(RadarIndex r, std::uint64_t id) const {
  return identity_->labelOf(r, id);
}

AssociationFrontEnd::Accepted AssociationFrontEnd::accept(std::span<const LocalTrackReport> batch,
                                                          double t, bool own_times) {
  // Accept, then store as each track's latest report.
  Accepted acc;
  std::set<TrackKey> seen;
  for (std::size_t k = 0; k < batch.size(); ++k) {
    const LocalTrackReport& r = batch[k];
    ReportFault fault = checkPolar(r.radar, r.polar, sites_);
    if (fault == ReportFault::kNone && (!r.state.allFinite() || !r.covariance.allFinite()))
      fault = ReportFault::kInvalid;
    if (fault == ReportFault::kUnknownRadar) {
      ++counts_.rejected_unknown_radar;
      continue;
    }
    if (fault == ReportFault::kInvalid) {
      ++counts_.rejected_invalid;
      continue;
    }
    if (fault == ReportFault::kGeometry) {
      ++counts_.rejected_geometry;
      continue;
    }
    auto& table = tracks_[r.radar];
    const auto it = table.find(r.local_id);
    if (!seen.insert({r.radar, r.local_id}).second ||
        (it != table.end() && it->second.latest.time_s == r.time_s)) {
      ++counts_.rejected_duplicate;
      continue;
    }
    if (it != table.end() && r.time_s < it->second.latest.time_s) {
      ++counts_.rejected_out_of_order;  // older than the track's latest report
      continue;
    }
    if (it != table.end()) {
      retire(it->second);
      if (own_times)
        period_s_[r.radar] = std::min(period_s_[r.radar], r.time_s - it->second.latest.time_s);
    }
    Track& tr = table[r.local_id];
    tr.latest = r;
    tr.used = false;
    tr.partner = false;
    acc.keys.push_back({r.radar, r.local_id});
    acc.index.push_back(k);
    acc.by_radar[r.radar].push_back(r.local_id);
  }
  // Each reporting radar's scan period: the shortest interval between its batches or, when
  // each report has its own time, between two reports of one track (a revolution that ended
  // early would otherwise make it short).
  for (const auto& [r, ids] : acc.by_radar) {
    if (own_times) {
      last_batch_s_[static_cast<std::size_t>(r)] = t;
      continue;
    }
    const auto ri = static_cast<std::size_t>(r);
    if (t > last_batch_s_[ri]) period_s_[ri] = std::min(period_s_[ri], t - last_batch_s_[ri]);
    last_batch_s_[ri] = t;
  }
  return acc;
}

void AssociationFrontEnd::dropStaleTracks(double t, const std::vector<TrackKey>* accepted) {
  // Tracks that stopped reporting are dropped, then their links in one pass (a pass per
  // dropped track would grow with tracks times links).
  std::set<TrackKey> dropped;
  // Never a track of this batch (whose reports at their own times may be older than t).
  std::set<TrackKey> reported;
  if (accepted) reported.insert(accepted->begin(), accepted->end());
  for (RadarIndex r = 0; r < static_cast<RadarIndex>(tracks_.size()); ++r)
    for (auto it = tracks_[r].begin(); it != tracks_[r].end();) {
      if (t - it->second.latest.time_s <= ageLimit(r, options_.max_missed_scans) ||
          reported.count({r, it->first})) {
        ++it;
        continue;
      }
      retire(it->second);
      dropped.insert({r, it->first});
      label_.erase({r, it->first});
      it = tracks_[r].erase(it);
    }
  if (!dropped.empty())
    for (auto l = links_.begin(); l != links_.end();) {
      const bool gone =
          dropped.count({l->first.ra, l->first.ia}) || dropped.count({l->first.rb, l->first.ib});
      l = gone ? links_.erase(l) : std::next(l);
    }
}

void AssociationFrontEnd::compensatedPoint(const Report& rep, Vec3& p, Mat3& P,
                                           Sensitivity& D) const {
  Mat3 J;
  p = compensate(rep.radar, rep.polar, &J, D);
  P = convertedCovariance(J, current_[rep.radar].sigma) +
      rep.extra_sigma_m * rep.extra_sigma_m * Mat3::Identity();
}

bool AssociationFrontEnd::agrees(const Report& mine, const Report& partner) const {
  Vec3 p0, p1;
  Mat3 P0, P1;
  Sensitivity D0, D1;
  compensatedPoint(mine, p0, P0, D0);
  compensatedPoint(partner, p1, P1, D1);
  Mat3 S = P0 + P1;
  if (options_.mode == AssociationMode::kEstimated) S += biasSpread(D0, &D1);
  const Vec3 d = p0 - p1;
  return d.dot(S.ldlt().solve(d)) <= options_.gate;
}

void AssociationFrontEnd::alignTargetScans(const std::vector<TrackKey>& accepted,
                                           const std::map<TrackKey, std::uint64_t>& cl, Scan& out) {
  // Each reporting track with a confirmed cluster takes, from every other member, its latest
  // report if unused and recent, moved to the time of its own report along the member's
  // velocity (forwards or backwards); every report goes into at most one target-scan.
  std::map<std::uint64_t, std::vector<TrackKey>> members;
  for (const auto& [k, c] : cl) members[c].push_back(k);
  for (const TrackKey& k : accepted) {
    Track& me = tracks_[k.first].at(k.second);
    const auto c = cl.find(k);
    if (c == cl.end()) continue;
    me.partner = true;
    if (me.used) continue;
    std::vector<Report> reps;
    const Report mine{k.first, c->second, me.latest.polar};
    for (const TrackKey& m : members[c->second]) {
      if (m == k) continue;
      Track& other = tracks_[m.first].at(m.second);
      const double dt = me.latest.time_s - other.latest.time_s;
      if (other.used || std::abs(dt) > options_.max_align_s) continue;
      // Moved in the partner radar's own axes, in which its report is polar.
      const RadarSite& partner = sites_[m.first];
      const Vec3 local = localFromPolar(partner, other.latest.polar) +
                         dt * (partner.axes.transpose() * other.latest.state.tail<3>());
      Report rep{m.first, c->second, polarFromLocal(partner, local)};
      rep.extra_sigma_m =
          std::sqrt(dt * dt * other.latest.covariance.bottomRightCorner<3, 3>().trace() +
                    options_.process_noise * std::abs(dt * dt * dt) / 3.0);
      // Least squares has no defence against a misassociated pair, so a partner in gross
      // disagreement with this report is rejected before it reaches the estimator.
      if (options_.mode != AssociationMode::kTruth && !agrees(mine, rep)) {
        other.used = true;  // decided: this report is not the same aircraft's
        ++counts_.rejected_inconsistent;
        continue;
      }
      reps.push_back(rep);
      other.used = true;
      ++counts_.used;
    }
    if (reps.empty()) continue;
    reps.push_back(mine);
    me.used = true;
    ++counts_.used;
    for (const Report& r : reps) out.reports.push_back(r);
  }
}

Scan AssociationFrontEnd::process(std::span<const LocalTrackReport> batch,
                                  const BiasInformation& info, double time_s) {
  Scan out;
  batch_labels_.assign(batch.size(), kNoLabel);
  if (batch.empty()) return out;
  const bool own_times = !std::isnan(time_s);
  const double t = own_times ? time_s : batch[0].time_s;
  for (const LocalTrackReport& r : batch) {
    if (!own_times && r.time_s != t)
      throw InputError("batch", "reports of one batch must share one time: " + std::to_string(t) +
                                    " and " + std::to_string(r.time_s));
    if (own_times && !(r.time_s <= t))
      throw InputError("batch", "a report at " + std::to_string(r.time_s) +
                                    " s is not at or before the batch's time " + std::to_string(t) +
                                    " s");
  }
  out.time_s = t;
  counts_.received += static_cast<std::int64_t>(batch.size());
  if (!std::isfinite(t) || t < last_time_) {
    if (std::isfinite(t))
      counts_.rejected_out_of_order += static_cast<std::int64_t>(batch.size());
    else
      counts_.rejected_invalid += static_cast<std::int64_t>(batch.size());
    return out;
  }
  last_time_ = t;
  updateBias(info);
  const Accepted acc = accept(batch, t, own_times);
  dropStaleTracks(t, own_times ? &acc.keys : nullptr);
  // One association cycle per radar pair with a reporting radar (pairs of two reporting
  // radars once, with the higher index as the B side).
  for (const auto& [b, ids] : acc.by_radar)
    for (RadarIndex a = 0; a < static_cast<RadarIndex>(tracks_.size()); ++a) {
      if (a == b || tracks_[a].empty()) continue;
      if (acc.by_radar.count(a) && a > b) continue;
      associatePair(a, b, t, ids);
    }
  const auto cl = clusters();
  relabel(cl);
  for (std::size_t i = 0; i < acc.keys.size(); ++i)
    batch_labels_[acc.index[i]] = label_.at(acc.keys[i]);
  alignTargetScans(acc.keys, cl, out);
  counts_.pending = counts_.received - counts_.used - counts_.unassociated - counts_.not_aligned -
                    counts_.rejected();
  return out;
}

void AssociationFrontEnd::relabel(const std::map<TrackKey, std::uint64_t>& clusters) {
  // Groups: the clusters, and every other track alone. The larger groups choose first (ties
  // by their first track), each the label most of its members carry (ties: the smallest)
  // among those no group has taken yet, or a new one; every member then carries it. A label
  // thus follows the majority of its aircraft's tracks: when one radar's tracker swaps two
  // tracks, each cluster keeps its label and the swapped tracks change theirs.
  std::map<std::uint64_t, std::vector<TrackKey>> by_cluster;
  for (const auto& [k, c] : clusters) by_cluster[c].push_back(k);
  std::vector<std::vector<TrackKey>*> groups;
  groups.reserve(by_cluster.size());
  for (auto& [c, m] : by_cluster) groups.push_back(&m);
  std::stable_sort(groups.begin(), groups.end(), [](const auto* a, const auto* b) {
    return a->size() != b->size() ? a->size() > b->size() : a->front() < b->front();
  });
  std::unordered_set<std::uint64_t> taken;
  taken.reserve(2 * label_.size() + 16);
  std::map<std::uint64_t, int> votes;
  for (const auto* g : groups) {
    votes.clear();
    for (const TrackKey& k : *g) {
      const auto it = label_.find(k);
      if (it != label_.end() && !taken.count(it->second)) ++votes[it->second];
    }
    std::uint64_t chosen = kNoLabel;
    int most = 0;
    for (const auto& [label, n] : votes)  // ascending labels: the smallest wins a tie
      if (n > most) {
        most = n;
        chosen = label;
      }
    if (chosen == kNoLabel) chosen = next_label_++;
    taken.insert(chosen);
    for (const TrackKey& k : *g) label_[k] = chosen;
  }
  // The tracks in no cluster, each alone (groups of one, after the clusters, in track order).
  for (RadarIndex r = 0; r < static_cast<RadarIndex>(tracks_.size()); ++r)
    for (const auto& [id, t] : tracks_[r]) {
      const TrackKey k{r, id};
      if (clusters.count(k)) continue;
      auto [it, fresh] = label_.try_emplace(k, kNoLabel);
      if (fresh || taken.count(it->second)) it->second = next_label_++;
      taken.insert(it->second);
    }
}

void AssociationFrontEnd::finish() {
  for (auto& table : tracks_)
    for (auto& [id, t] : table) retire(t);
  counts_.pending = counts_.received - counts_.used - counts_.unassociated - counts_.not_aligned -
                    counts_.rejected();
}

}  // namespace radreg::association
