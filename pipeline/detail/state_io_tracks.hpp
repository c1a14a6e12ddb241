// The state file's parts of the tracked path (the local trackers and the front end) in JSON,
// and the helpers the state file's writer and reader share. Private to pipeline/.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "radreg/association/front_end.hpp"
#include "radreg/association/revolution.hpp"
#include "radreg/association/tracker.hpp"
#include "radreg/engine/state_node.hpp"

namespace radreg::pipeline::detail {

using json = nlohmann::json;
using Reader = StateReader;

inline json vec(const VecX& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

inline json mat(const MatX& m) {
  json a = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    a.push_back(std::move(row));
  }
  return a;
}

// A number that may be infinite (a time or period not known yet): "inf" and "-inf" as text.
inline json extended(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

template <int R, int C>
Eigen::Matrix<double, R, C> fixedMatrix(const Reader& r) {
  const MatX m = r.matrix();
  if (m.rows() != R || m.cols() != C)
    r.fail("must be " + std::to_string(R) + " x " + std::to_string(C) + ", got " +
           std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  return m;
}

RadarIndex readRadarIndex(const Reader& r);

json trackerJson(const association::LocalTracker::State& t);
json frontEndJson(const association::AssociationFrontEnd::State& f);
association::LocalTracker::State readTracker(const Reader& r);
association::AssociationFrontEnd::State readFrontEnd(const Reader& r);
json revolutionJson(const association::RevolutionSplitter::State& s);
association::RevolutionSplitter::State readRevolution(const Reader& r);
/// Plots as [time_s, radar, target, range, azimuth, elevation] rows.
json heldPlotsJson(const std::vector<std::pair<double, Report>>& plots);
std::vector<std::pair<double, Report>> readHeldPlots(const Reader& r);
/// A list of [radar, local_id, label]: the front end's and the pipeline's track labels.
std::vector<std::pair<std::pair<RadarIndex, std::uint64_t>, std::uint64_t>> readTrackLabels(
    const Reader& labels);

}  // namespace radreg::pipeline::detail
