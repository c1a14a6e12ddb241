#include "radreg/association/tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>

#include "radreg/association/assignment.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::association {

void TrackerOptions::validate() const {
  if (!(std::isfinite(process_noise) && process_noise >= 0.0))
    throw InputError("tracker.process_noise", "must be >= 0, got " + std::to_string(process_noise));
  if (!(gate > 0.0)) throw InputError("tracker.gate", "must be > 0, got " + std::to_string(gate));
  if (confirm_hits < 1 || confirm_window < confirm_hits)
    throw InputError("tracker.confirm_hits", "need 1 <= confirm_hits <= confirm_window, got " +
                                                 std::to_string(confirm_hits) + " of " +
                                                 std::to_string(confirm_window));
  if (delete_misses < 1)
    throw InputError("tracker.delete_misses", "must be >= 1, got " + std::to_string(delete_misses));
  if (!(initial_speed_sigma > 0.0))
    throw InputError("tracker.initial_speed_sigma",
                     "must be > 0, got " + std::to_string(initial_speed_sigma));
}

LocalTracker::LocalTracker(RadarSite site, TrackerOptions options, std::uint64_t first_id)
    : site_(std::move(site)), options_(options), next_id_(first_id) {
  options_.validate();
}

void LocalTracker::restore(const State& state) {
  std::vector<std::uint64_t> ids;
  for (std::size_t i = 0; i < state.tracks.size(); ++i) {
    const LocalTrack& t = state.tracks[i];
    const std::string f = "tracks[" + std::to_string(i) + "]";
    if (!(std::isfinite(t.time_s) && t.x.allFinite() && t.P.allFinite()))
      throw InputError(f, "time, state and covariance must be finite");
    if (t.hits < 0 || t.misses < 0 || t.age < 0)
      throw InputError(f, "hits, misses and age must be >= 0");
    if (t.id >= state.next_id)
      throw InputError(f + ".id", "must be below next_id (" + std::to_string(state.next_id) +
                                      "), got " + std::to_string(t.id));
    ids.push_back(t.id);
  }
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end())
    throw InputError("tracks", "a track number is given twice");
  next_id_ = state.next_id;
  tracks_ = state.tracks;
}

void LocalTracker::swapIds(std::uint64_t a, std::uint64_t b) {
  for (LocalTrack& t : tracks_) {
    if (t.id == a)
      t.id = b;
    else if (t.id == b)
      t.id = a;
  }
}

namespace {

// Predictor: constant velocity with white acceleration q.
void predictTrack(LocalTrack& t, double time_s, double q) {
  const double dt = time_s - t.time_s;
  if (dt <= 0.0) return;  // never backwards (a plot of a revolution before the track's time)
  Mat6 F = Mat6::Identity();
  F.topRightCorner<3, 3>() = dt * Mat3::Identity();
  Mat6 Q = Mat6::Zero();
  Q.topLeftCorner<3, 3>() = q * dt * dt * dt / 3.0 * Mat3::Identity();
  Q.topRightCorner<3, 3>() = Q.bottomLeftCorner<3, 3>() = q * dt * dt / 2.0 * Mat3::Identity();
  Q.bottomRightCorner<3, 3>() = q * dt * Mat3::Identity();
  t.x = F * t.x;
  t.P = F * t.P * F.transpose() + Q;
  t.time_s = time_s;
}

// Updater: the Kalman update with position z of covariance R, in Joseph form.
void updateTrack(LocalTrack& t, const Vec3& z, const Mat3& R) {
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>().setIdentity();
  const Mat3 S = H * t.P * H.transpose() + R;
  const Eigen::Matrix<double, 6, 3> K = t.P * H.transpose() * S.inverse();
  t.x += K * (z - H * t.x);
  const Mat6 IKH = Mat6::Identity() - K * H;
  t.P = IKH * t.P * IKH.transpose() + K * R * K.transpose();
}

// Gater and associator: chi-square on the position innovation, candidates from a horizontal
// grid; then a 2-D assignment per component of the gating graph.
Assignment assignReports(const std::vector<LocalTrack>& tracks, const std::vector<Vec3>& z,
                         const std::vector<Mat3>& R, double gate) {
  double rmax = 0.0, rz = 0.0;
  std::vector<Vec3> predicted;
  for (const LocalTrack& t : tracks) {
    rmax = std::max(rmax, t.P.topLeftCorner<3, 3>().trace());
    predicted.push_back(t.x.head<3>());
  }
  for (const Mat3& r : R) rz = std::max(rz, r.trace());
  const double radius = std::sqrt(gate) * (std::sqrt(rmax) + std::sqrt(rz));
  std::vector<GatedPair> gated;
  for (const auto& [i, j] : nearbyPairs(predicted, z, radius)) {
    const Vec3 d = z[static_cast<std::size_t>(j)] - predicted[static_cast<std::size_t>(i)];
    const Mat3 S = tracks[static_cast<std::size_t>(i)].P.topLeftCorner<3, 3>() +
                   R[static_cast<std::size_t>(j)];
    const double d2 = d.dot(S.ldlt().solve(d));
    if (d2 <= gate) gated.push_back({i, j, d2});
  }
  return solveSparseAssignment(static_cast<int>(tracks.size()), static_cast<int>(z.size()), gated,
                               0.5 * gate);
}

// Gater and associator of a revolution: each candidate pair is gated with the track predicted
// to that plot's time. The candidates come from the tracks at the middle of the revolution,
// within a reach widened by how far a track can move in half its span.
Assignment assignPlots(const std::vector<LocalTrack>& tracks, const std::vector<Vec3>& z,
                       const std::vector<Mat3>& R, std::span<const double> times, double gate,
                       double q) {
  const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
  const double mid = 0.5 * (*lo + *hi), half = 0.5 * (*hi - *lo);
  double reach = 0.0, rz = 0.0;
  std::vector<Vec3> at_mid;
  for (const LocalTrack& t : tracks) {
    LocalTrack p = t;
    predictTrack(p, std::max(mid, t.time_s) + half, q);  // the widest the position gets
    const double speed =
        t.x.tail<3>().norm() + std::sqrt(gate * t.P.bottomRightCorner<3, 3>().trace());
    reach = std::max(reach, std::sqrt(gate * p.P.topLeftCorner<3, 3>().trace()) + speed * half);
    at_mid.push_back(t.x.head<3>() + (mid - t.time_s) * t.x.tail<3>());
  }
  for (const Mat3& r : R) rz = std::max(rz, r.trace());
  const double radius = reach + std::sqrt(gate * rz);
  std::vector<GatedPair> gated;
  for (const auto& [i, j] : nearbyPairs(at_mid, z, radius)) {
    LocalTrack p = tracks[static_cast<std::size_t>(i)];
    predictTrack(p, times[static_cast<std::size_t>(j)], q);
    const Vec3 d = z[static_cast<std::size_t>(j)] - p.x.head<3>();
    const Mat3 S = p.P.topLeftCorner<3, 3>() + R[static_cast<std::size_t>(j)];
    const double d2 = d.dot(S.ldlt().solve(d));
    if (d2 <= gate) gated.push_back({i, j, d2});
  }
  return solveSparseAssignment(static_cast<int>(tracks.size()), static_cast<int>(z.size()), gated,
                               0.5 * gate);
}

// Each report's position in the common frame and its converted covariance.
void convertReports(const RadarSite& site, const std::vector<Report>& reports, std::vector<Vec3>& z,
                    std::vector<Mat3>& R) {
  z.resize(reports.size());
  R.resize(reports.size());
  for (std::size_t j = 0; j < reports.size(); ++j) {
    Mat3 J;
    z[j] = commonFromPolar(site, reports[j].polar, &J);
    R[j] = convertedCovariance(J, site.sigma);
  }
}

}  // namespace

std::vector<LocalTrackReport> LocalTracker::scan(double time_s, const std::vector<Report>& reports,
                                                 std::vector<std::size_t>* report_index) {
  std::vector<Vec3> z;
  std::vector<Mat3> R;
  convertReports(site_, reports, z, R);
  for (LocalTrack& t : tracks_) predictTrack(t, time_s, options_.process_noise);
  const Assignment sol = assignReports(tracks_, z, R, options_.gate);
  return update(sol, z, R, reports, time_s, {}, report_index);
}

std::vector<LocalTrackReport> LocalTracker::revolution(const std::vector<Report>& reports,
                                                       std::span<const double> times,
                                                       std::vector<std::size_t>* report_index) {
  if (times.size() != reports.size())
    throw InputError("times", "a revolution of " + std::to_string(reports.size()) +
                                  " reports has " + std::to_string(times.size()) + " times");
  for (double t : times)
    if (!std::isfinite(t)) throw InputError("times", "must be finite, got " + std::to_string(t));
  std::vector<Vec3> z;
  std::vector<Mat3> R;
  convertReports(site_, reports, z, R);
  if (reports.empty() || tracks_.empty()) {
    Assignment none;
    none.row_to_col.assign(tracks_.size(), -1);
    none.col_to_row.assign(reports.size(), -1);
    return update(none, z, R, reports, 0.0, times, report_index);
  }
  const Assignment sol = assignPlots(tracks_, z, R, times, options_.gate, options_.process_noise);
  return update(sol, z, R, reports, 0.0, times, report_index);
}

std::vector<LocalTrackReport> LocalTracker::update(const Assignment& sol,
                                                   const std::vector<Vec3>& z,
                                                   const std::vector<Mat3>& R,
                                                   const std::vector<Report>& reports,
                                                   double time_s, std::span<const double> times,
                                                   std::vector<std::size_t>* report_index) {
  const bool own_times = !times.empty() || reports.empty();
  auto timeOf = [&](std::size_t j) { return own_times ? times[j] : time_s; };
  std::vector<LocalTrackReport> out;
  if (report_index) report_index->clear();
  std::vector<LocalTrack> kept;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    LocalTrack& t = tracks_[i];
    ++t.age;
    const int j = sol.row_to_col[i];
    const auto ju = static_cast<std::size_t>(j);
    if (j >= 0) {
      if (own_times) predictTrack(t, times[ju], options_.process_noise);
      updateTrack(t, z[ju], R[ju]);
      ++t.hits;
      t.misses = 0;
      if (!t.confirmed && t.hits >= options_.confirm_hits) t.confirmed = true;
    } else {
      ++t.misses;
    }
    const bool failed_initiation = !t.confirmed && t.age >= options_.confirm_window;
    if (t.misses >= options_.delete_misses || failed_initiation) continue;
    if (t.confirmed && j >= 0) {
      out.push_back({timeOf(ju), reports[ju].radar, t.id, t.x, t.P, reports[ju].polar});
      if (report_index) report_index->push_back(ju);
    }
    kept.push_back(t);
  }
  for (std::size_t j = 0; j < z.size(); ++j) {
    if (sol.col_to_row[j] >= 0) continue;
    LocalTrack t;
    t.id = next_id_++;
    t.time_s = timeOf(j);
    t.x.head<3>() = z[j];
    t.P.setZero();
    t.P.topLeftCorner<3, 3>() = R[j];
    t.P.bottomRightCorner<3, 3>() =
        options_.initial_speed_sigma * options_.initial_speed_sigma * Mat3::Identity();
    t.hits = 1;
    t.age = 1;
    kept.push_back(t);
  }
  tracks_ = std::move(kept);
  return out;
}

}  // namespace radreg::association
