#include "radreg/sim/scenario.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"

namespace radreg::sim {

int Scenario::numScans() const {
  // A small tolerance so that 600 / 4 gives 150 scans despite rounding.
  return static_cast<int>(std::floor(duration_s / period_s + 1e-9));
}

std::vector<RadarSite> Scenario::sites() const {
  std::vector<RadarSite> out;
  out.reserve(radars.size());
  for (const RadarSpec& r : radars) out.push_back({r.id, r.position, r.sigma});
  return out;
}

VecX Scenario::trueBias() const {
  VecX b(kBiasDim * static_cast<int>(radars.size()));
  for (std::size_t i = 0; i < radars.size(); ++i)
    b.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(i))) = radars[i].bias;
  return b;
}

std::vector<TruthTrack> Scenario::truthTracks() const {
  std::vector<TruthTrack> tracks(targets.size());
  const int scans = numScans();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    tracks[t].samples.reserve(static_cast<std::size_t>(scans) * radars.size());
    for (int k = 0; k < scans; ++k) {
      const double time = scanTime(k);
      for (std::size_t r = 0; r < radars.size(); ++r)
        tracks[t].samples.push_back(
            {static_cast<RadarIndex>(r), time, targets[t].positionAt(time)});
    }
  }
  return tracks;
}

void Scenario::validate() const {
  auto fail = [](const std::string& field, const std::string& what, double v) {
    std::ostringstream os;
    os << what << ", got " << v;
    throw InputError(field, os.str());
  };
  if (name.empty()) throw InputError("name", "must not be empty");
  if (!(std::isfinite(period_s) && period_s > 0.0)) fail("period_s", "must be > 0", period_s);
  if (!(std::isfinite(duration_s) && duration_s >= period_s))
    fail("duration_s", "must be finite and >= period_s", duration_s);
  validateSites(sites());
  for (std::size_t i = 0; i < radars.size(); ++i)
    for (int k = 0; k < kBiasDim; ++k)
      if (!std::isfinite(radars[i].bias[k]))
        fail("radars[" + std::to_string(i) + "].bias", "must be finite", radars[i].bias[k]);
  if (targets.empty()) throw InputError("targets", "the target list is empty");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string field = "targets[" + std::to_string(i) + "]";
    if (targets[i].id.empty()) throw InputError(field + ".id", "must not be empty");
    if (!ids.insert(targets[i].id).second)
      throw InputError(field + ".id", "duplicate id '" + targets[i].id + "'");
    if (!targets[i].position.allFinite()) throw InputError(field + ".position_m", "must be finite");
    if (!targets[i].velocity.allFinite())
      throw InputError(field + ".velocity_mps", "must be finite");
  }
}

}  // namespace radreg::sim
