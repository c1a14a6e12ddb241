#include "radreg/sim/asterix_writer.hpp"

#include <cmath>
#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {

AsterixRun asterixRecording(const Scenario& sc, const std::vector<pipeline::RadarScan>& scans,
                            const std::vector<pipeline::TimedReference>& references) {
  for (std::size_t r = 0; r < sc.radars.size(); ++r)
    if (!sc.radars[r].sac_sic)
      throw InputError("radars[" + std::to_string(r) + "].sac_sic",
                       "an ASTERIX recording needs every radar's sac_sic: [SAC, SIC] (radar '" +
                           sc.radars[r].id + "' has none)");
  const std::optional<pipeline::GeodeticFrame> frame = sc.frame();
  const auto sites = sc.sites();
  std::vector<pipeline::asterix::Cat048Plot> plots;
  for (const pipeline::RadarScan& s : scans)
    for (std::size_t i = 0; i < s.reports.size(); ++i) {
      const std::size_t r = static_cast<std::size_t>(s.radar);
      const Vec3& z = s.reports[i].polar;
      pipeline::asterix::Cat048Plot p;
      p.sac = sc.radars[r].sac_sic->sac;
      p.sic = sc.radars[r].sac_sic->sic;
      p.time_of_day_s = std::fmod(s.time_s, 86400.0);
      p.simulated = true;
      p.range_m = z[kRange];
      p.azimuth_rad = z[kAzimuth];
      // What the 3-D radar computes from its (biased) range and elevation, at its surveyed site.
      p.height_m = pipeline::heightOfReport(sites[r], frame ? &*frame : nullptr, z);
      const bool target = !s.labels.empty() && s.labels[i] != association::kNoLabel;
      p.type = target ? 7 : 1;  // Mode S roll-call + PSR, or a primary plot (clutter)
      if (target) p.aircraft_address = kFirstAddress + static_cast<std::uint32_t>(s.labels[i]);
      plots.push_back(p);
    }
  AsterixRun out;
  out.bytes = pipeline::asterix::encodeCat048(plots);
  out.plots = static_cast<std::int64_t>(plots.size());
  if (!references.empty()) {
    if (!frame)
      throw InputError("references",
                       "ADS-B positions are WGS-84: the scenario's radars must be given by "
                       "position_wgs84 to write its cooperative targets");
    std::vector<pipeline::asterix::Cat021Report> adsb;
    for (const pipeline::TimedReference& t : references) {
      const pipeline::Geodetic g = frame->geodetic(t.reference.position);
      pipeline::asterix::Cat021Report a;
      a.sac = sc.radars[0].sac_sic->sac;
      a.sic = 0xF0;  // the ADS-B ground station
      a.time_of_day_s = std::fmod(t.time_s, 86400.0);
      a.lat_deg = g.lat_deg;
      a.lon_deg = g.lon_deg;
      a.geometric_height_m = g.height_m;
      a.target_address = kFirstAddress + static_cast<std::uint32_t>(t.reference.target);
      a.nacp = pipeline::asterix::nacpOf(2.4477 * t.reference.sigma_m);
      adsb.push_back(a);
    }
    const auto bytes = pipeline::asterix::encodeCat021(adsb);
    out.bytes.insert(out.bytes.end(), bytes.begin(), bytes.end());
    out.adsb = static_cast<std::int64_t>(adsb.size());
  }
  return out;
}

std::vector<pipeline::TimedReference> simulatedReferences(const Scenario& sc,
                                                          const BiasModel& model,
                                                          std::uint64_t seed) {
  std::vector<pipeline::TimedReference> out;
  bool any = false;
  for (const auto& t : sc.targets) any = any || t.reference_sigma_m > 0.0;
  if (!any) return out;
  std::mt19937_64 rng(seed);
  for (const Scan& s : simulateRun(sc, model, rng).scans)
    for (const ReferenceReport& r : s.references) out.push_back({s.time_s, r});
  return out;
}

}  // namespace radreg::sim
