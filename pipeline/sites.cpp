#include "radreg/pipeline/sites.hpp"

#include "radreg/pipeline/yaml_document.hpp"

#include <cmath>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {

RadarSite SiteSpec::site() const {
  RadarSite s{id,       position, sigma,        axes,
              measures, datum,    refraction_k, std::min(max_range_m, kMaxRangeM)};
  s.flight_level = flight_level;
  return s;
}

double defaultFlightLevelSigmaM() {
  const double quantum = 25.0 * 0.3048;
  return std::sqrt(quantum * quantum / 12.0 + 15.0 * 15.0);
}

void completeAtmosphere(std::vector<RadarSite>& sites, const std::optional<Atmosphere>& known) {
  bool flight_levels = false;
  for (RadarSite& s : sites)
    if (s.flight_level) {
      s.atmosphere = known ? *known : Atmosphere{};
      flight_levels = true;
    }
  if (!flight_levels || known) return;
  RadarSite block{"atmosphere", Vec3::Zero(), Vec3::Ones()};  // scales 1 hPa and 1 K (eq. 8)
  block.measures = Measures::kAtmosphere;
  sites.push_back(block);
}

RadarPrior atmospherePrior() {
  RadarPrior p;
  p.estimate = defaultEstimate(Measures::kAtmosphere);
  return p;
}

RadarPrior SiteSpec::prior() const {
  RadarPrior p;
  p.reference = reference;
  p.estimate = estimate;
  p.sigma = prior_sigma;
  p.mean = prior_mean;
  return p;
}

std::vector<RadarSite> Sites::sites() const {
  std::vector<RadarSite> out;
  out.reserve(radars.size());
  for (const SiteSpec& r : radars) out.push_back(r.site());
  completeAtmosphere(out, atmosphere);
  return out;
}

std::vector<RadarPrior> Sites::priors() const {
  std::vector<RadarPrior> out;
  out.reserve(radars.size());
  for (const SiteSpec& r : radars) out.push_back(r.prior());
  if (atmosphereIndex(sites()) >= 0) out.push_back(atmospherePrior());
  return out;
}

std::optional<GeodeticFrame> Sites::frame() const {
  if (radars.empty() || !radars[0].wgs84) return std::nullopt;
  return GeodeticFrame(origin_wgs84 ? *origin_wgs84 : *radars[0].wgs84);
}

Network Sites::network() const {
  Network net;
  net.sites = sites();
  net.priors = priors();
  if (const auto f = frame()) net.earth_centre_m = f->earthCentre();
  return net;
}

std::vector<AsterixSource> Sites::asterixSources() const {
  std::vector<AsterixSource> sources;
  for (std::size_t r = 0; r < radars.size(); ++r) {
    if (!radars[r].sac_sic)
      throw InputError("radars[" + std::to_string(r) + "].sac_sic",
                       "--asterix needs every radar's sac_sic: [SAC, SIC] in the sites file "
                       "(radar '" +
                           radars[r].id + "' has none)");
    sources.push_back(*radars[r].sac_sic);
  }
  return sources;
}

void Sites::validate() const {
  if (radars.empty()) throw InputError("radars", "the radar list is empty");
  std::vector<const SiteSpec*> all;
  for (const SiteSpec& r : radars) all.push_back(&r);
  validateSiteSpecs(all);
}

const std::vector<std::string>& siteKeys() {
  static const std::vector<std::string> keys = {
      "id",    "position_m",  "position_wgs84", "measures",   "estimate",  "refraction_k",
      "sigma", "max_range_m", "prior_sigma",    "prior_mean", "reference", "sac_sic"};
  return keys;
}

namespace {

Measures readMeasures(const YamlReader& rd, const YAML::Node& n, const std::string& fm,
                      bool& flight_level) {
  auto is = [&](const char* a, const char* b, const char* c) {
    return n.IsSequence() && n.size() == 3 && n[0].IsScalar() && n[0].Scalar() == a &&
           n[1].IsScalar() && n[1].Scalar() == b && n[2].IsScalar() && n[2].Scalar() == c;
  };
  if (is("range", "azimuth", "height")) return Measures::kRangeAzimuthHeight;
  if (n.IsSequence() && n.size() == 2 && n[0].IsScalar() && n[0].Scalar() == "range" &&
      n[1].IsScalar() && n[1].Scalar() == "azimuth") {
    flight_level = true;  // a 2-D radar: its heights are the flight levels (sec. 22)
    return Measures::kRangeAzimuthHeight;
  }
  if (!is("range", "azimuth", "elevation"))
    rd.error(n, fm,
             "must be [range, azimuth, elevation], [range, azimuth, height] or [range, azimuth] "
             "(a 2-D radar, heights from flight levels), got " +
                 rd.show(n));
  return Measures::kRangeAzimuthElevation;
}

BiasMask readEstimate(const YamlReader& rd, const YAML::Node& n, const std::string& fe,
                      Measures ms) {
  if (!n.IsSequence()) rd.error(n, fe, "must be a list of bias components, got " + rd.show(n));
  BiasMask estimate = {};
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string fk = fe + "[" + std::to_string(k) + "]";
    const std::string key = rd.text(n[k], fk);
    int c = -1;
    for (int j = 0; j < kBiasDim; ++j)
      if (key == componentUnits(ms, j).key) c = j;
    if (c < 0) {
      rd.error(n[k], fk,
               "must be one of range_m, azimuth_deg, " + componentUnits(ms, kElevation).key +
                   ", range_gain, time_offset_s, got '" + key + "'");
    }
    if (estimate[static_cast<std::size_t>(c)]) rd.error(n[k], fk, "lists '" + key + "' twice");
    estimate[static_cast<std::size_t>(c)] = true;
  }
  return estimate;
}

// The prior keys of a site: reference, prior_sigma and prior_mean.
void readPrior(const YamlReader& rd, const YAML::Node& r, const std::string& f, SiteSpec& spec) {
  const Measures ms = spec.measures;
  if (r["reference"].IsDefined()) {
    const YAML::Node n = r["reference"];
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
      rd.error(n, f + ".reference", "must be true or false, got " + rd.show(n));
    spec.reference = v;
  }
  if (r["prior_sigma"].IsDefined()) {
    const YAML::Node p = r["prior_sigma"];
    const std::string fp = f + ".prior_sigma";
    if (spec.reference)
      rd.error(p, fp,
               "radar '" + spec.id +
                   "' is a reference (known to be bias-free) and cannot also have a "
                   "prior_sigma: give one or the other");
    // Every estimated component needs its prior; a range gain or time offset that is not
    // estimated may go without (nothing known of it: an infinite sigma).
    BiasMask need{true, true, true, spec.estimate[kRangeGain], spec.estimate[kTimeOffset]};
    BiasVec none = BiasVec::Zero();
    none[kRangeGain] = none[kTimeOffset] = std::numeric_limits<double>::infinity();
    spec.prior_sigma = rd.biasComponents(p, fp, ms, need, true, none);
  }
  if (r["prior_mean"].IsDefined()) {
    const YAML::Node m = r["prior_mean"];
    const std::string fm = f + ".prior_mean";
    if (!spec.prior_sigma) rd.error(m, fm, "needs prior_sigma (how well the mean is known)");
    spec.prior_mean = rd.biasComponents(m, fm, ms, {}, false);
  }
}

AsterixSource readSacSic(const YamlReader& rd, const YAML::Node& n, const std::string& f,
                         const std::vector<const SiteSpec*>& before) {
  if (!n.IsSequence() || n.size() != 2)
    rd.error(n, f + ".sac_sic", "must be [SAC, SIC], got " + rd.show(n));
  int v[2];
  for (int k = 0; k < 2; ++k) {
    const std::string fk = f + ".sac_sic[" + std::to_string(k) + "]";
    const double x = rd.number(n[k], fk);
    if (!(x >= 0.0 && x <= 255.0 && x == std::floor(x)))
      rd.error(n[k], fk, "must be a whole number 0 .. 255, got " + rd.show(n[k]));
    v[k] = static_cast<int>(x);
  }
  for (std::size_t j = 0; j < before.size(); ++j)
    if (before[j]->sac_sic && before[j]->sac_sic->sac == v[0] && before[j]->sac_sic->sic == v[1])
      rd.error(n, f + ".sac_sic", "radars[" + std::to_string(j) + "] has it too");
  return AsterixSource{static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1])};
}

// A site's id and position: one of position_m and position_wgs84, the same kind as the first
// site's.
void readPosition(const YamlReader& rd, const YAML::Node& r, const std::string& f,
                  const std::vector<const SiteSpec*>& before, SiteSpec& spec) {
  spec.id = rd.text(rd.required(r, f, "id"), f + ".id");
  for (const SiteSpec* o : before)
    if (o->id == spec.id) rd.error(r["id"], f + ".id", "duplicate id '" + spec.id + "'");
  if (r["position_m"].IsDefined() == r["position_wgs84"].IsDefined())
    rd.error(r, f, "needs one of position_m and position_wgs84");
  if (r["position_m"].IsDefined())
    spec.position = rd.vec3(r["position_m"], f + ".position_m");
  else
    spec.wgs84 = rd.geodetic(r["position_wgs84"], f + ".position_wgs84");
  if (!before.empty() && spec.wgs84.has_value() != before[0]->wgs84.has_value())
    rd.error(r, f,
             "every radar is given by position_wgs84, or every one by position_m (radars[0] "
             "is given by " +
                 std::string(before[0]->wgs84 ? "position_wgs84" : "position_m") + ")");
}

}  // namespace

void readSite(const YamlReader& rd, const YAML::Node& r, const std::string& f,
              const std::vector<const SiteSpec*>& before, SiteSpec& spec) {
  readPosition(rd, r, f, before, spec);
  if (r["measures"].IsDefined())
    spec.measures = readMeasures(rd, r["measures"], f + ".measures", spec.flight_level);
  if (r["refraction_k"].IsDefined()) {
    spec.refraction_k = rd.positive(r["refraction_k"], f + ".refraction_k");
    if (!spec.wgs84)
      rd.error(r["refraction_k"], f + ".refraction_k",
               "needs a curved earth: a radar given by position_wgs84");
  }
  const Measures ms = spec.measures;
  if (spec.flight_level)  // the pressure altitude's sigma has a default
    spec.sigma = rd.componentsOf<kPolarDim>(rd.required(r, f, "sigma"), f + ".sigma", ms,
                                            {true, true, false}, true,
                                            Vec3(0.0, 0.0, defaultFlightLevelSigmaM()), "", 1.0);
  else
    spec.sigma = rd.components(rd.required(r, f, "sigma"), f + ".sigma", ms, true, true);
  // A radar that measures height estimates no height bias unless asked: without references
  // only the differences of heights are seen (docs/model.md sec. 17).
  spec.estimate = defaultEstimate(ms);
  if (r["estimate"].IsDefined()) {
    spec.estimate = readEstimate(rd, r["estimate"], f + ".estimate", ms);
    if (spec.flight_level && spec.estimate[kHeight])
      rd.error(r["estimate"], f + ".estimate",
               "a 2-D radar has no height bias of its own: its heights are the aircraft's "
               "flight levels (the atmosphere is estimated when not given)");
  }
  if (r["max_range_m"].IsDefined())
    spec.max_range_m = rd.positive(r["max_range_m"], f + ".max_range_m");
  readPrior(rd, r, f, spec);
  if (r["sac_sic"].IsDefined()) spec.sac_sic = readSacSic(rd, r["sac_sic"], f, before);
}

std::shared_ptr<const GeodeticFrame> placeSites(const YamlReader& rd, const YAML::Node& root,
                                                const std::vector<SiteSpec*>& radars,
                                                std::optional<Geodetic>& origin_wgs84) {
  if (root["origin_wgs84"].IsDefined()) {
    if (!radars[0]->wgs84)
      rd.error(root["origin_wgs84"], "origin_wgs84", "needs radars given by position_wgs84");
    origin_wgs84 = rd.geodetic(root["origin_wgs84"], "origin_wgs84");
  }
  std::shared_ptr<const GeodeticFrame> frame;
  if (radars[0]->wgs84) {  // the sites in the frame tangent at the origin
    frame = std::make_shared<const GeodeticFrame>(origin_wgs84 ? *origin_wgs84 : *radars[0]->wgs84);
    for (SiteSpec* r : radars) {
      r->position = frame->position(*r->wgs84);
      r->axes = frame->axes(*r->wgs84);
      r->datum = heightDatum(*r->wgs84);
    }
  }

  return frame;
}

// Text shown to a terminal and written into reports: no control characters (escape sequences).
// Names reach terminals, CSV files and plots: no control characters, C0 or C1 (U+0085 is a
// line break to some readers), no line or paragraph separators and no bidirectional controls
// (U+202E turns the text after it around on a terminal), and valid UTF-8.
void checkPrintable(const std::string& field, const std::string& text) {
  const auto refuse = [&](std::uint32_t code) {
    std::ostringstream os;
    os << "must not contain control or direction characters (U+" << std::hex << std::uppercase
       << code << " in the text)";
    throw InputError(field, os.str());
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::uint32_t code = c;
    int n = 0;
    if (c >= 0x80) {
      if ((c & 0xE0) == 0xC0) {
        n = 1;
        code = c & 0x1F;
      } else if ((c & 0xF0) == 0xE0) {
        n = 2;
        code = c & 0x0F;
      } else if ((c & 0xF8) == 0xF0) {
        n = 3;
        code = c & 0x07;
      } else {
        throw InputError(field, "is not valid UTF-8 (byte " + std::to_string(i) + ")");
      }
      if (i + static_cast<std::size_t>(n) >= text.size())
        throw InputError(field, "is not valid UTF-8 (cut at byte " + std::to_string(i) + ")");
    }
    for (int k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((d & 0xC0) != 0x80)
        throw InputError(field, "is not valid UTF-8 (byte " + std::to_string(i + k) + ")");
      code = (code << 6) | (d & 0x3F);
    }
    i += static_cast<std::size_t>(n) + 1;
    if (code < 0x20 || code == 0x7F || (code >= 0x80 && code <= 0x9F) || code == 0x2028 ||
        code == 0x2029 || code == 0x200E || code == 0x200F || (code >= 0x202A && code <= 0x202E) ||
        (code >= 0x2066 && code <= 0x2069))
      refuse(code);
  }
}

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what, double v) {
  std::ostringstream os;
  os << what << ", got " << v;
  throw InputError(field, os.str());
}

// Angles as a file gives them, in degrees, so that the message shows the value written. The
// third component is a height (m) for a radar that measures height.
void checkSigmaAngles(const std::string& field, const Vec3& sg, bool height) {
  const double az = sg[kAzimuth] * kRadToDeg, el = sg[kElevation] * kRadToDeg;
  if (!(az > 0.0 && az < 180.0)) fail(field + ".azimuth_deg", "must be in (0, 180) deg", az);
  if (height) {
    if (!(sg[kHeight] > 0.0 && sg[kHeight] <= kMaxCoordinateM))
      fail(field + ".height_m", "must be positive and within the coordinate limit", sg[kHeight]);
  } else if (!(el > 0.0 && el < 90.0)) {
    fail(field + ".elevation_deg", "must be in (0, 90) deg", el);
  }
}

}  // namespace

void checkCoordinate(const std::string& field, const Vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(p[k]) <= kMaxCoordinateM))
      fail(field + "[" + std::to_string(k) + "]",
           "must be finite and within +-" + std::to_string(int(kMaxCoordinateM)) + " m", p[k]);
}

void checkBiasValues(const std::string& field, const BiasVec& b, Measures m) {
  const bool height = m == Measures::kRangeAzimuthHeight;
  if (!std::isfinite(b[kRange])) fail(field + ".range_m", "must be finite", b[kRange]);
  const double az = b[kAzimuth] * kRadToDeg, el = b[kElevation] * kRadToDeg;
  if (!(az > -180.0 && az <= 180.0)) fail(field + ".azimuth_deg", "must be in (-180, 180] deg", az);
  if (height) {
    if (!(std::abs(b[kHeight]) <= kMaxCoordinateM))
      fail(field + ".height_m", "must be finite and within the coordinate limit", b[kHeight]);
  } else if (!(std::abs(el) < 90.0)) {
    fail(field + ".elevation_deg", "must be in (-90, 90) deg", el);
  }
  if (!(std::abs(b[kRangeGain]) < kMaxRangeGain))
    fail(field + ".range_gain", "must be inside (-0.1, 0.1)", b[kRangeGain]);
  if (!(std::abs(b[kTimeOffset]) < kMaxTimeOffsetS))
    fail(field + ".time_offset_s", "must be inside (-10, 10) s", b[kTimeOffset]);
}

void validateSiteSpecs(const std::vector<const SiteSpec*>& radars) {
  // The sigmas in the file's own units first (validateSites would name them in radians).
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const std::string f = "radars[" + std::to_string(i) + "].sigma";
    const bool height = radars[i]->measures == Measures::kRangeAzimuthHeight;
    const Vec3& sg = radars[i]->sigma;
    checkSigmaAngles(f, sg, height);
    if (!(sg[kRange] >= kMinSigmaM && sg[kRange] <= kMaxSigmaM))
      fail(f + ".range_m", "must be in [1e-6, 1e4] m", sg[kRange]);
    if (!(sg[kAzimuth] >= kMinSigmaRad && sg[kAzimuth] <= kMaxSigmaRad))
      fail(f + ".azimuth_deg", "must be in [5.7e-9, 11.46] deg", sg[kAzimuth] * kRadToDeg);
    if (height ? !(sg[kHeight] >= kMinSigmaM && sg[kHeight] <= kMaxSigmaM)
               : !(sg[kElevation] >= kMinSigmaRad && sg[kElevation] <= kMaxSigmaRad))
      fail(f + (height ? ".height_m" : ".elevation_deg"),
           height ? "must be in [1e-6, 1e4] m" : "must be in [5.7e-9, 11.46] deg",
           height ? sg[kHeight] : sg[kElevation] * kRadToDeg);
  }
  std::vector<RadarSite> sites;
  std::vector<RadarPrior> priors;
  for (const SiteSpec* r : radars) {
    sites.push_back(r->site());
    priors.push_back(r->prior());
  }
  validateSites(sites);
  bool all_reference = true;
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const std::string f = "radars[" + std::to_string(i) + "]";
    const SiteSpec& r = *radars[i];
    checkPrintable(f + ".id", r.id);
    checkCoordinate(f + ".position_m", r.position);
    if (!(r.max_range_m > 0.0)) fail(f + ".max_range_m", "must be > 0", r.max_range_m);
    if (r.prior_sigma) {
      if (!(std::isfinite((*r.prior_sigma)[kRange]) && (*r.prior_sigma)[kRange] > 0.0))
        fail(f + ".prior_sigma.range_m", "must be > 0", (*r.prior_sigma)[kRange]);
      checkSigmaAngles(f + ".prior_sigma", r.prior_sigma->head<kPolarDim>(),
                       r.measures == Measures::kRangeAzimuthHeight);
      if (!((*r.prior_sigma)[kRangeGain] > 0.0))  // infinite: nothing known beforehand
        fail(f + ".prior_sigma.range_gain", "must be > 0", (*r.prior_sigma)[kRangeGain]);
      if (!((*r.prior_sigma)[kTimeOffset] > 0.0))
        fail(f + ".prior_sigma.time_offset_s", "must be > 0", (*r.prior_sigma)[kTimeOffset]);
    }
    if (r.prior_mean != BiasVec::Zero()) {
      if (!r.prior_sigma) throw InputError(f + ".prior_mean", "needs prior_sigma");
      checkBiasValues(f + ".prior_mean", r.prior_mean, r.measures);
    }
    bool any_estimated = false;
    for (int k = 0; k < kBiasDim; ++k) any_estimated = any_estimated || r.estimated(k);
    all_reference = all_reference && !any_estimated;
  }
  if (all_reference)
    throw InputError("radars",
                     "every radar is declared a reference (known to be bias-free) or estimates "
                     "nothing: nothing is left to estimate; leave `reference` off at least one");
  validatePriors(priors, radars.size(), &sites);
}

AtmosphereSpec readAtmosphere(const YamlReader& rd, const YAML::Node& n) {
  if (!n.IsMap()) rd.error(n, "atmosphere", "must be {qnh_hpa, temperature_offset_k}");
  rd.checkKeys(n, "atmosphere", {"qnh_hpa", "temperature_offset_k", "known"});
  AtmosphereSpec a;
  a.value.qnh_hpa = rd.number(rd.required(n, "atmosphere", "qnh_hpa"), "atmosphere.qnh_hpa");
  a.value.temperature_offset_k = rd.number(rd.required(n, "atmosphere", "temperature_offset_k"),
                                           "atmosphere.temperature_offset_k");
  if (n["known"].IsDefined()) {
    const YAML::Node k = n["known"];
    if (!YAML::convert<bool>::decode(k, a.known))
      rd.error(k, "atmosphere.known", "must be true or false, got " + rd.show(k));
  }
  try {
    a.value.validate("atmosphere");
  } catch (const InputError& e) {
    rd.error(n, e.field(), e.what() + e.field().size() + 2);  // the message after "field: "
  }
  return a;
}

Sites parseSites(const std::string& text, const std::string& source) {
  YamlReader rd(source);
  const YAML::Node root = loadDocument(text, source, rd);
  if (!root.IsMap()) rd.error(root, "(file)", "must be a mapping with a radars list");
  // A scenario file is a sites file: its other keys are the simulator's.
  rd.checkKeys(root, "",
               {"name", "period_s", "duration_s", "seed", "origin_wgs84", "radars", "targets",
                "atmosphere"});
  Sites out;
  if (root["name"].IsDefined()) out.name = rd.text(root["name"], "name");
  if (root["atmosphere"].IsDefined())
    if (const AtmosphereSpec a = readAtmosphere(rd, root["atmosphere"]); a.known)
      out.atmosphere = a.value;
  const YAML::Node radars = rd.required(root, "", "radars");
  if (!radars.IsSequence() || radars.size() == 0)
    rd.error(radars, "radars", "must be a non-empty list, got " + rd.show(radars));
  std::vector<std::string> keys = siteKeys();
  for (const char* k : kSimulatorRadarKeys) keys.push_back(k);
  out.radars.reserve(radars.size());
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const std::string f = "radars[" + std::to_string(i) + "]";
    rd.checkKeys(radars[i], f, keys);
    std::vector<const SiteSpec*> before;
    for (const SiteSpec& s : out.radars) before.push_back(&s);
    SiteSpec spec;
    readSite(rd, radars[i], f, before, spec);
    out.radars.push_back(std::move(spec));
  }
  std::vector<SiteSpec*> all;
  for (SiteSpec& s : out.radars) all.push_back(&s);
  placeSites(rd, root, all, out.origin_wgs84);
  try {
    out.validate();
  } catch (const InputError& e) {
    rethrowAtLine(root, source, e);
  }
  return out;
}

Sites loadSites(const std::string& path) {
  return parseSites(readDocumentFile(path, "sites"), path);
}

}  // namespace radreg::pipeline
