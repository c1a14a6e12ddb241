#include "radreg/association/revolution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "radreg/association/local_track.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::association {

namespace {

constexpr double kTurn = 2.0 * kPi;

// Azimuth in [0, 2 pi): north is 0 whatever turn the report was given in.
double turnAzimuth(double a) {
  const double r = std::fmod(a, kTurn);
  return r < 0.0 ? r + kTurn : r;
}

double degrees(double rad) { return rad * 180.0 / kPi; }

}  // namespace

const char* toString(TimeStamps s) {
  switch (s) {
    case TimeStamps::kUnknown:
      return "auto";
    case TimeStamps::kPerScan:
      return "scan";
    case TimeStamps::kPerPlot:
      return "plot";
  }
  return "?";
}

TimeStamps timeStampsFromString(const std::string& name, const std::string& field) {
  for (TimeStamps s : {TimeStamps::kUnknown, TimeStamps::kPerScan, TimeStamps::kPerPlot})
    if (name == toString(s)) return s;
  throw InputError(field, "must be auto, scan or plot, got '" + name + "'");
}

void RevolutionOptions::validate() const {
  auto positive = [](const char* f, double v) {
    if (!(v > 0.0 && std::isfinite(v))) {
      std::ostringstream os;
      os << "must be a finite number > 0, got " << v;
      throw InputError(f, os.str());
    }
  };
  positive("revolution.min_period_s", min_period_s);
  positive("revolution.max_period_s", max_period_s);
  if (!(max_period_s >= min_period_s)) {
    std::ostringstream os;
    os << "must be at least min_period_s (" << min_period_s << "), got " << max_period_s;
    throw InputError("revolution.max_period_s", os.str());
  }
  if (!(slack_deg >= 0.0 && slack_deg < 90.0)) {
    std::ostringstream os;
    os << "must be in [0, 90) deg, got " << slack_deg;
    throw InputError("revolution.slack_deg", os.str());
  }
  if (!(scan_spread_deg > 0.0 && scan_spread_deg <= 360.0)) {
    std::ostringstream os;
    os << "must be in (0, 360] deg, got " << scan_spread_deg;
    throw InputError("revolution.scan_spread_deg", os.str());
  }
}

RevolutionSplitter::RevolutionSplitter(RevolutionOptions options, TimeStamps stamps)
    : options_(options), stamps_(stamps) {
  options_.validate();
}

double RevolutionSplitter::openSince() const {
  return open_.times.empty() ? std::numeric_limits<double>::infinity() : open_.times.front();
}

bool RevolutionSplitter::startsNew(double time_s, double azimuth_rad) const {
  if (open_.times.empty()) return false;
  const double dt = time_s - open_.times.back();
  if (dt <= 0.0) return false;  // one time: one dwell of the beam
  const double before = turnAzimuth(open_.reports.back().polar[kAzimuth]);
  const double now = turnAzimuth(azimuth_rad);
  const double forward = degrees(turnAzimuth(now - before));  // [0, 360)
  const double slowest = 360.0 / options_.max_period_s * dt;
  const double fastest = 360.0 / options_.min_period_s * dt;
  // A little behind, within a short time: the same dwell, in the other order.
  if (360.0 - forward <= options_.slack_deg) return slowest > options_.slack_deg;
  if (now < before) return true;  // turned forwards past north
  return forward + options_.slack_deg < slowest || forward > fastest + options_.slack_deg;
}

void RevolutionSplitter::add(double time_s, std::span<const Report> reports,
                             std::span<const std::uint64_t> labels, std::vector<Revolution>& done) {
  if (!labels.empty() && labels.size() != reports.size())
    throw InputError("labels", std::to_string(reports.size()) + " reports and " +
                                   std::to_string(labels.size()) + " labels");
  if (reports.empty()) return;
  if (stamps_ != TimeStamps::kPerScan && reports.size() >= 2) {
    // The spread of one time's azimuths: 360 less the widest gap between them.
    std::vector<double> az;
    for (const Report& r : reports) az.push_back(degrees(turnAzimuth(r.polar[kAzimuth])));
    std::sort(az.begin(), az.end());
    double gap = az.front() + 360.0 - az.back();
    for (std::size_t i = 1; i < az.size(); ++i) gap = std::max(gap, az[i] - az[i - 1]);
    if (stamps_ == TimeStamps::kUnknown && 360.0 - gap > options_.scan_spread_deg) {
      stamps_ = TimeStamps::kPerScan;
      north(done);  // what was held as plots is one revolution of its own
    }
  }
  auto append = [&](Revolution& into) {
    for (std::size_t i = 0; i < reports.size(); ++i) {
      into.reports.push_back(reports[i]);
      into.times.push_back(time_s);
      into.labels.push_back(labels.empty() ? kNoLabel : labels[i]);
    }
  };
  if (stamps_ == TimeStamps::kPerScan) {
    Revolution scan;
    append(scan);
    scan.one_time = true;
    done.push_back(std::move(scan));
    return;
  }
  if (startsNew(time_s, reports.front().polar[kAzimuth])) north(done);
  append(open_);
}

void RevolutionSplitter::expire(double time_s, std::vector<Revolution>& done) {
  if (openSince() + options_.max_period_s < time_s) north(done);
}

void RevolutionSplitter::north(std::vector<Revolution>& done) {
  if (open_.reports.empty()) return;
  open_.one_time = open_.times.front() == open_.times.back();
  done.push_back(std::move(open_));
  open_ = Revolution{};
}

void RevolutionSplitter::restore(const State& state) {
  const Revolution& o = state.open;
  if (o.times.size() != o.reports.size() || o.labels.size() != o.reports.size())
    throw InputError("open", "needs one time and one label per report");
  for (std::size_t i = 0; i < o.times.size(); ++i)
    if (!std::isfinite(o.times[i]) || (i > 0 && o.times[i] < o.times[i - 1]))
      throw InputError("open.times", "must be finite and in time order");
  stamps_ = state.stamps;
  open_ = o;
}

}  // namespace radreg::association
