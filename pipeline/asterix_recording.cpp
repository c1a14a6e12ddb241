#include "radreg/pipeline/asterix_recording.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

constexpr double kDay = 86400.0;
// A NACp bound is a 95 % circle: for an isotropic Gaussian error in the plane it is 2.4477
// sigma (the chi-square(2) 0.95 quantile's square root).
constexpr double kCircle95 = 2.4477;

// Times of day, in file order, as one continuous time: each is put within half a day of the
// one before (a recording that crosses midnight goes on the next day).
class Clock {
 public:
  explicit Clock(double start = std::numeric_limits<double>::quiet_NaN()) : last_(start) {}
  double operator()(double tod) {
    if (!std::isfinite(last_)) {
      last_ = tod;
      return tod;
    }
    double t = tod + kDay * std::round((last_ - tod) / kDay);
    last_ = t;
    return t;
  }

 private:
  double last_;
};

}  // namespace

double heightOfReport(const RadarSite& site, const GeodeticFrame* frame, const Vec3& polar) {
  if (site.measures == Measures::kRangeAzimuthHeight) return polar[kHeight];
  const Vec3 p = commonFromPolar(site, polar);
  return frame ? frame->geodetic(p).height_m : p[kUp];
}

double elevationForHeight(const RadarSite& site, const GeodeticFrame* frame, double range_m,
                          double azimuth_rad, double height_m) {
  if (!(range_m > 0.0) || !std::isfinite(height_m)) return std::nan("");
  auto height = [&](double el) {
    return heightOfReport(site, frame, Vec3(range_m, azimuth_rad, el)) - height_m;
  };
  // The height grows with elevation from the lowest ray up to the zenith; bisection on
  // [-pi/2, pi/2] brackets it, Newton steps from a first guess converge in a few.
  double lo = -kPi / 2 + 1e-9, hi = kPi / 2 - 1e-9;
  if (height(lo) > 0.0 || height(hi) < 0.0) return std::nan("");
  const double site_h = frame ? frame->geodetic(site.position).height_m : site.position[kUp];
  const double s = (height_m - site_h) / range_m - (frame ? range_m / (2.0 * 6371e3) : 0.0);
  double el = std::asin(std::clamp(s, -1.0, 1.0));
  for (int it = 0; it < 60; ++it) {
    const double f = height(el);
    if (std::abs(f) < 1e-6) return el;  // 1e-6 m: an elevation to 1e-11 rad
    if (f > 0.0)
      hi = std::min(hi, el);
    else
      lo = std::max(lo, el);
    const double h = 1e-7;
    const double d = (height(el + h) - f) / h;
    double next = d > 0.0 ? el - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    el = next;
  }
  return el;
}

Recording recordingFromAsterix(const asterix::Decoded& decoded, const std::vector<RadarSite>& sites,
                               const std::vector<AsterixSource>& sources,
                               const GeodeticFrame* frame) {
  if (sources.size() != sites.size())
    throw InputError("sac_sic", "one SAC/SIC per radar (" + std::to_string(sites.size()) +
                                    "), got " + std::to_string(sources.size()));
  std::map<std::pair<int, int>, RadarIndex> radar_of;
  for (std::size_t r = 0; r < sources.size(); ++r)
    if (!radar_of
             .emplace(std::pair{int{sources[r].sac}, int{sources[r].sic}},
                      static_cast<RadarIndex>(r))
             .second)
      throw InputError("radars[" + std::to_string(r) + "].sac_sic",
                       "SAC " + std::to_string(sources[r].sac) + " SIC " +
                           std::to_string(sources[r].sic) + " is another radar's too");
  Recording out;
  RecordingCounts& c = out.counts;
  c.other_blocks = decoded.other_blocks;
  struct Plot {
    double time_s;
    RadarIndex radar;
    Report report;
    std::uint64_t label;
  };
  std::vector<Plot> plots;
  Clock clock;
  bool all_addressed = true;
  for (const asterix::Cat048Plot& p : decoded.plots) {
    ++c.plots;
    const double t = clock(p.time_of_day_s);
    const auto it = radar_of.find({p.sac, p.sic});
    if (it == radar_of.end()) {
      ++c.plots_unknown_source;
      continue;
    }
    if (!p.range_m || !p.azimuth_rad) {
      ++c.plots_no_position;
      continue;
    }
    if (!p.height_m) {
      ++c.plots_no_height;
      continue;
    }
    const RadarSite& site = sites[static_cast<std::size_t>(it->second)];
    const double az = wrapAngle(*p.azimuth_rad);
    Report rep;
    rep.radar = it->second;
    if (site.measures == Measures::kRangeAzimuthHeight) {
      // The height is the measurement itself, with the radar's own height sigma.
      rep.polar = Vec3(*p.range_m, az, *p.height_m);
    } else {
      const double el = elevationForHeight(site, frame, *p.range_m, az, *p.height_m);
      if (!std::isfinite(el)) {
        ++c.plots_height_unreachable;
        continue;
      }
      rep.polar = Vec3(*p.range_m, az, el);
    }
    const std::uint64_t label =
        p.aircraft_address ? std::uint64_t{*p.aircraft_address} : association::kNoLabel;
    all_addressed = all_addressed && p.aircraft_address.has_value();
    rep.target = label;
    plots.push_back({t, it->second, rep, label});
    ++c.plots_used;
  }
  out.labelled = all_addressed && !plots.empty();
  std::stable_sort(plots.begin(), plots.end(), [](const Plot& a, const Plot& b) {
    return a.time_s != b.time_s ? a.time_s < b.time_s : a.radar < b.radar;
  });
  for (const Plot& p : plots) {
    if (out.scans.empty() || out.scans.back().time_s != p.time_s ||
        out.scans.back().radar != p.radar) {
      out.scans.emplace_back();
      out.scans.back().time_s = p.time_s;
      out.scans.back().radar = p.radar;
    }
    out.scans.back().reports.push_back(p.report);
    out.scans.back().labels.push_back(p.label);
  }
  // The ADS-B reports' day is that of the plots around them: one clock, started where the
  // plots' started.
  Clock adsb_clock(decoded.plots.empty() ? std::nan("") : decoded.plots.front().time_of_day_s);
  for (const asterix::Cat021Report& a : decoded.adsb) {
    ++c.adsb;
    if (!a.target_address) {
      ++c.adsb_no_address;
      continue;
    }
    if (!a.time_of_day_s || !a.lat_deg || !a.lon_deg || !a.geometric_height_m) {
      ++c.adsb_no_position;
      continue;
    }
    const double bound = a.nacp ? asterix::nacpBound95(*a.nacp) : 0.0;
    if (!(bound > 0.0)) {
      ++c.adsb_no_accuracy;
      continue;
    }
    if (!frame) {
      ++c.adsb_flat_sites;
      continue;
    }
    TimedReference ref;
    ref.time_s = adsb_clock(*a.time_of_day_s);
    ref.reference.target = *a.target_address;
    ref.reference.position = frame->position({*a.lat_deg, *a.lon_deg, *a.geometric_height_m});
    ref.reference.sigma_m = bound / kCircle95;
    out.references.push_back(ref);
    ++c.references_used;
  }
  std::stable_sort(
      out.references.begin(), out.references.end(),
      [](const TimedReference& a, const TimedReference& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace radreg::pipeline
