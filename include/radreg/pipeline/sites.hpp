// Sites files (docs/formats.md, "Sites files"): a network's radars as a registration is told
// about them, in YAML or JSON. Every scenario file is a sites file too: the keys only the
// simulator reads (biases, coverage, scan times, targets) are allowed and left to it.
#pragma once

#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radreg/engine/network.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/pipeline/asterix_source.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {

/// The most a sites (or scenario) file may hold.
inline constexpr std::size_t kMaxDocumentBytes = 64u << 20;

/// One radar of a sites file.
struct SiteSpec {
  std::string id;
  Vec3 position = Vec3::Zero();  ///< Surveyed ENU position in the common frame, m.
  /// range m, azimuth rad, elevation rad (height m for a radar that measures height).
  Vec3 sigma = Vec3::Ones();
  /// What it measures: elevation (a 3-D radar) or the target's height (RadarSite::measures).
  Measures measures = Measures::kRangeAzimuthElevation;
  /// Which bias components are estimated (RadarPrior::estimate); default defaultEstimate().
  BiasMask estimate = defaultEstimate(Measures::kRangeAzimuthElevation);
  /// Whether bias component k is estimated: listed in `estimate`, and not a reference's.
  bool estimated(int k) const { return !reference && estimate[static_cast<std::size_t>(k)]; }
  /// A 2-D radar (`measures: [range, azimuth]`): its heights are the aircraft's flight levels
  /// (RadarSite::flight_level), and sigma's third is their pressure altitude's.
  bool flight_level = false;
  /// Where its heights are measured from: the ellipsoid at its site (WGS-84), or flat.
  HeightDatum datum;
  /// Effective earth radius factor of its rays (RadarSite::refraction_k): 1 for straight rays.
  double refraction_k = 1.0;
  double max_range_m = std::numeric_limits<double>::infinity();  ///< Its instrumented range.
  /// Gaussian prior on the bias (m, rad, rad, gain, s; an infinite one: nothing known).
  std::optional<BiasVec> prior_sigma;
  BiasVec prior_mean = BiasVec::Zero();  ///< ... and its mean (with prior_sigma only).
  bool reference = false;                ///< Declared bias-free.
  /// Its own east, north, up axes in the common frame (RadarSite::axes). Identity in a flat
  /// (position_m) network.
  Mat3 axes = Mat3::Identity();
  /// Where it stands on the WGS-84 ellipsoid, when it was given so (position_wgs84); then
  /// `position` and `axes` are its site in the network's GeodeticFrame.
  std::optional<Geodetic> wgs84;
  /// Its ASTERIX data source identifier (I048/010), for recordings in and out.
  std::optional<AsterixSource> sac_sic;

  /// What the engine is told of it.
  RadarSite site() const;
  RadarPrior prior() const;
};

/// A network as a sites file gives it.
/// The default sigma of a flight level's pressure altitude (m): Mode S's 25 ft steps
/// (7.62 m / sqrt(12) = 2.2 m) and 15 m of altimetry error, root-sum-squared.
double defaultFlightLevelSigmaM();

/// Gives the 2-D radars of `sites` (RadarSite::flight_level) the atmosphere `known`, or when
/// there is none, the ISA and an atmosphere block after the radars (docs/model.md sec. 22).
void completeAtmosphere(std::vector<RadarSite>& sites, const std::optional<Atmosphere>& known);
/// The atmosphere block's prior entry: it estimates QNH and temperature, nothing known of them.
RadarPrior atmospherePrior();

struct Sites {
  std::string name = "sites";
  std::vector<SiteSpec> radars;
  /// The atmosphere the 2-D radars' flight levels are read in (`atmosphere: {qnh_hpa,
  /// temperature_offset_k}`). Without it, a network with 2-D radars estimates one beside the
  /// biases: sites() and priors() then end with the atmosphere block (Measures::kAtmosphere).
  std::optional<Atmosphere> atmosphere;
  /// With radars on WGS-84 sites: the origin of the common frame (the tangent frame there;
  /// default the first radar's site).
  std::optional<Geodetic> origin_wgs84;

  std::vector<RadarSite> sites() const;
  std::vector<RadarPrior> priors() const;
  /// The common frame when the radars are on WGS-84, else empty (one flat frame).
  std::optional<GeodeticFrame> frame() const;
  /// The sites, priors and references, and for WGS-84 sites the earth's centre in the common
  /// frame (what the motion model needs): the network a Pipeline registers.
  Network network() const;
  /// Every radar's SAC/SIC; throws InputError naming the radar without one.
  std::vector<AsterixSource> asterixSources() const;
  /// The value rules of the radars (validateSiteSpecs).
  void validate() const;
};

/// Loads and validates a sites file (.yaml, .yml or .json). Throws InputError whose message
/// starts with "<path>:<line>: <field>: ".
Sites loadSites(const std::string& path);
/// Parses and validates sites text; `source` names it in error messages.
Sites parseSites(const std::string& text, const std::string& source);

/// The value rules of sites (each throws InputError naming the field, e.g.
/// "radars[1].sigma.azimuth_deg", and the value in the file's own units): sigmas within
/// their limits, positions within kMaxCoordinateM, printable ids, priors and prior means
/// that make sense, something left to estimate, and the network's own checks
/// (validateSites, validatePriors).
void validateSiteSpecs(const std::vector<const SiteSpec*>& radars);

/// A bias's values (or a prior mean's), as a file gives them: angles in degrees within their
/// ranges, a height within the coordinate limit, range gain and time offset inside their
/// limits; throws InputError naming `field`.<component> and the value.
void checkBiasValues(const std::string& field, const BiasVec& b, Measures m);
/// Throws InputError naming `field[k]` for a coordinate of `p` not finite or beyond
/// +-kMaxCoordinateM.
void checkCoordinate(const std::string& field, const Vec3& p);

/// |x|, |y|, |z| of a position in a file.
inline constexpr double kMaxCoordinateM = 1e7;

/// Throws InputError naming `field` unless `text` is printable ASCII or UTF-8 text (no control
/// characters): ids and names end up in reports and terminals.
void checkPrintable(const std::string& field, const std::string& text);

}  // namespace radreg::pipeline
