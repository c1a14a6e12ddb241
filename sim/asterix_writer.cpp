#include "radreg/sim/asterix_writer.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/pipeline.hpp"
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
  if (!references.empty() && !frame)
    throw InputError("references",
                     "ADS-B positions are WGS-84: the scenario's radars must be given by "
                     "position_wgs84 to write its cooperative targets");
  auto plotsOf = [&](const pipeline::RadarScan& s) {
    std::vector<pipeline::asterix::Cat048Plot> plots;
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
      if (sites[r].flight_level)  // a 2-D radar: the aircraft's flight level (I048/090 only)
        p.flight_level = z[kHeight] / kFlightLevelM;
      else  // what the 3-D radar computes from its (biased) range and elevation, at its site
        p.height_m = pipeline::heightOfReport(sites[r], frame ? &*frame : nullptr, z);
      const bool target = !s.labels.empty() && s.labels[i] != association::kNoLabel;
      p.type = target ? 7 : 1;  // Mode S roll-call + PSR, or a primary plot (clutter)
      if (target) p.aircraft_address = kFirstAddress + static_cast<std::uint32_t>(s.labels[i]);
      plots.push_back(p);
    }
    return plots;
  };
  auto adsbOf = [&](const pipeline::TimedReference& t) {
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
    return a;
  };
  // In time order, as a recorder writes what it receives: each radar scan's plots in their own
  // CAT048 block(s), the ADS-B reports of a time in a CAT021 block before the plots of that time.
  AsterixRun out;
  auto append = [&](const std::vector<std::uint8_t>& bytes) {
    out.bytes.insert(out.bytes.end(), bytes.begin(), bytes.end());
  };
  std::size_t j = 0;
  auto adsbUntil = [&](double t) {
    while (j < references.size() && references[j].time_s <= t) {
      std::vector<pipeline::asterix::Cat021Report> adsb;
      const double tr = references[j].time_s;
      for (; j < references.size() && references[j].time_s == tr; ++j)
        adsb.push_back(adsbOf(references[j]));
      append(pipeline::asterix::encodeCat021(adsb));
      out.adsb += static_cast<std::int64_t>(adsb.size());
    }
  };
  for (const pipeline::RadarScan& s : scans) {
    adsbUntil(s.time_s);
    const auto plots = plotsOf(s);
    if (plots.empty()) continue;
    append(pipeline::asterix::encodeCat048(plots));
    out.plots += static_cast<std::int64_t>(plots.size());
  }
  adsbUntil(std::numeric_limits<double>::infinity());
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
