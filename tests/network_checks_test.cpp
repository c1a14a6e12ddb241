// The pipeline's network checks (docs/model.md sec. 10) on reports from a generator written
// apart from sim/ (its own geometry, motion and noise): four radars, one of which may have its
// azimuth bias jump at half time.
//
// Statistics, over fixed seeds (printed on failure):
// - false alarms: on fault-free data a check alarms with probability at most alpha (0.01) for
//   the consistency and change tests plus at most 0.01 for the fit tests, so the runs with any
//   alarm are at most Binomial(n, 0.02); the count must lie below its 1 - 1e-3 quantile;
// - detection: a jump of 0.25 deg (one azimuth sigma) over 60 target-scans a minute gives a
//   change chi-square near 200 against a threshold near 22, a power above 1 - 1e-9 per run; the
//   jumping radar must be the one suspect in every run but a binomial 1e-3 tail at a power of
//   0.99.
// - through the tool: `register` names the radar and withholds its estimate; without the jump,
//   no alarm and everything applied.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "radreg/pipeline/pipeline.hpp"
#include "radreg/pipeline/state_io.hpp"
#include "tool_runner.hpp"

namespace radreg::pipeline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kPeriod = 5.0;
constexpr int kScans = 120;          // 600 s
constexpr double kJumpTime = 300.0;  // R3's azimuth bias jumps here, when asked
constexpr double kJump = 0.25 * kDeg;

// ---- The independent generator -----------------------------------------------------------

struct Radar {
  const char* id;
  double x, y, z;
  double bias_range_m, bias_azimuth_deg, bias_elevation_deg;
};
const Radar kRadars[4] = {{"N1", -25000, -15000, 30, 40, 0.2, -0.1},
                          {"N2", 22000, -18000, 80, -20, -0.3, 0.15},
                          {"N3", 18000, 24000, 10, 0, 0.1, 0.2},
                          {"N4", -20000, 21000, 150, 25, 0.4, -0.05}};
constexpr double kSigmaRange = 40.0, kSigmaAzimuthDeg = 0.25, kSigmaElevationDeg = 0.25;
constexpr double kMaxRange = 150000.0;

struct Row {
  double t;
  int radar;
  double range, azimuth, elevation;  // m, rad, rad
  int target;
};

// Straight, level flights; each radar reports every target within its range at every scan,
// time-ordered, with its own bias and Gaussian noise.
std::vector<Row> generate(std::uint64_t seed, bool jump) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  struct Flight {
    double x, y, z, vx, vy;
  };
  std::vector<Flight> flights(30);
  for (Flight& f : flights) {
    const double r = 90000.0 * std::sqrt(u(rng)), a = 2 * kPi * u(rng);
    const double speed = 120.0 + 130.0 * u(rng), course = 2 * kPi * u(rng);
    f = {r * std::sin(a), r * std::cos(a), 3000.0 + 8000.0 * u(rng), speed * std::sin(course),
         speed * std::cos(course)};
  }
  std::vector<Row> rows;
  for (int k = 1; k <= kScans; ++k) {
    const double t = kPeriod * k;
    for (int r = 0; r < 4; ++r) {
      const Radar& rad = kRadars[r];
      for (int i = 0; i < static_cast<int>(flights.size()); ++i) {
        const Flight& f = flights[static_cast<std::size_t>(i)];
        const double dx = f.x + f.vx * t - rad.x, dy = f.y + f.vy * t - rad.y, dz = f.z - rad.z;
        const double range = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (range > kMaxRange) continue;
        double az =
            std::atan2(dx, dy) + rad.bias_azimuth_deg * kDeg + kSigmaAzimuthDeg * kDeg * g(rng);
        if (jump && r == 2 && t >= kJumpTime) az += kJump;
        const double el = std::atan2(dz, std::hypot(dx, dy)) + rad.bias_elevation_deg * kDeg +
                          kSigmaElevationDeg * kDeg * g(rng);
        rows.push_back({t, r, range + rad.bias_range_m + kSigmaRange * g(rng),
                        std::remainder(az, 2 * kPi), el, i});
      }
    }
  }
  return rows;
}

Network network() {
  Network n;
  for (const Radar& r : kRadars)
    n.sites.push_back(
        {r.id, {r.x, r.y, r.z}, {kSigmaRange, kSigmaAzimuthDeg * kDeg, kSigmaElevationDeg * kDeg}});
  return n;
}

PipelineOptions options(bool labels) {
  PipelineOptions o;
  if (labels) {
    o.association.mode = association::AssociationMode::kTruth;
    o.direct_labels = true;
  }
  return o;
}

// Feeds the rows with from_s < time <= to_s.
void feed(Pipeline& p, const std::vector<Row>& rows, bool labels, double from_s, double to_s) {
  for (std::size_t i = 0; i < rows.size();) {
    if (!(rows[i].t > from_s && rows[i].t <= to_s)) {
      ++i;
      continue;
    }
    RadarScan s;
    s.time_s = rows[i].t;
    s.radar = rows[i].radar;
    for (; i < rows.size() && rows[i].t == s.time_s && rows[i].radar == s.radar; ++i) {
      Report rep;
      rep.radar = s.radar;
      rep.polar = {rows[i].range, rows[i].azimuth, rows[i].elevation};
      s.reports.push_back(rep);
      if (labels) s.labels.push_back(static_cast<std::uint64_t>(rows[i].target));
    }
    p.addRadarScan(s);
  }
}

NetworkDiagnostics checkRun(std::uint64_t seed, bool jump, bool labels) {
  Pipeline p(network(), std::make_shared<const AdditivePolarBias>(), options(labels));
  feed(p, generate(seed, jump), labels, -1.0, 1e9);
  p.finish();
  return p.diagnostics();
}

int falseAlarmLimit(int runs) {
  const boost::math::binomial_distribution<double> b(runs, 0.02);
  return static_cast<int>(boost::math::quantile(boost::math::complement(b, 1e-3)));
}

void expectFewFalseAlarms(bool labels, int runs, std::uint64_t seed0) {
  int alarms = 0;
  std::string which;
  for (int k = 0; k < runs; ++k) {
    const NetworkDiagnostics d = checkRun(seed0 + k, false, labels);
    ASSERT_TRUE(d.enabled);
    ASSERT_EQ(d.components, 1);
    ASSERT_EQ(d.edges.size(), 6u);
    if (d.consistency.alarm) {
      ++alarms;
      which += ' ';
      which += std::to_string(seed0 + k);
    }
  }
  std::printf("fault-free %s runs: %d of %d alarmed (limit %d)\n", labels ? "labelled" : "tracked",
              alarms, runs, falseAlarmLimit(runs));
  EXPECT_LE(alarms, falseAlarmLimit(runs)) << "alarms on fault-free runs, seeds" << which;
}

TEST(NetworkChecks, FaultFreeLabelledRunsRarelyAlarm) { expectFewFalseAlarms(true, 100, 5100); }

TEST(NetworkChecks, FaultFreeTrackedRunsRarelyAlarm) { expectFewFalseAlarms(false, 30, 5300); }

void expectTheJumpNamed(bool labels, int runs, std::uint64_t seed0) {
  const boost::math::binomial_distribution<double> b(runs, 0.99);
  const int least = static_cast<int>(boost::math::quantile(b, 1e-3));
  int named = 0;
  std::string missed;
  for (int k = 0; k < runs; ++k) {
    const std::uint64_t seed = seed0 + k;
    const NetworkDiagnostics d = checkRun(seed, true, labels);
    const bool ok = d.consistency.suspects == std::vector<RadarIndex>{2} &&
                    d.withheld == std::vector<RadarIndex>{2};
    named += ok ? 1 : 0;
    if (!ok) {
      missed += ' ';
      missed += std::to_string(seed);
    }
    for (const graph::EdgeTest& t : d.consistency.tests)
      if (t.alarm && t.kind == graph::EdgeTest::Kind::kChange) {
        EXPECT_TRUE(t.a == 2 || t.b == 2) << "seed " << seed;
        EXPECT_NEAR(t.time_s, kJumpTime, 60.0) << "seed " << seed;  // one block
      }
  }
  std::printf("%s: the jumping radar named alone in %d of %d runs (at least %d)\n",
              labels ? "labelled" : "tracked", named, runs, least);
  EXPECT_GE(named, least) << "the jumping radar was not the one suspect, seeds" << missed;
}

TEST(NetworkChecks, AJumpIsNamedWithItsTime) { expectTheJumpNamed(true, 100, 5500); }

TEST(NetworkChecks, AJumpIsNamedOnTheTrackedPath) { expectTheJumpNamed(false, 30, 5700); }

// Saved before the jump and resumed through the state file, the checks find what the
// uninterrupted run finds (to round-off: the estimator's resume is exact to about 1e-11).
TEST(NetworkChecks, TheChecksResumeFromTheState) {
  for (const bool labels : {true, false}) {
    const std::vector<Row> rows = generate(91, true);
    const auto model = std::make_shared<const AdditivePolarBias>();
    Pipeline whole(network(), model, options(labels));
    feed(whole, rows, labels, -1.0, 1e9);
    Pipeline first(network(), model, options(labels));
    feed(first, rows, labels, -1.0, 200.0);
    const std::string text = stateToJson(first.state());
    Pipeline second(network(), model, options(labels));
    second.restore(stateFromJson(text, "state"));
    feed(second, rows, labels, 200.0, 1e9);
    whole.finish();
    second.finish();
    const NetworkDiagnostics a = whole.diagnostics(), b = second.diagnostics();
    ASSERT_EQ(a.consistency.tests.size(), b.consistency.tests.size());
    for (std::size_t i = 0; i < a.consistency.tests.size(); ++i) {
      const double chi2 = a.consistency.tests[i].chi2;
      EXPECT_NEAR(chi2, b.consistency.tests[i].chi2, 1e-9 * std::max(1.0, chi2)) << i;
      EXPECT_EQ(a.consistency.tests[i].alarm, b.consistency.tests[i].alarm) << i;
    }
    EXPECT_EQ(a.consistency.suspects, std::vector<RadarIndex>{2}) << labels;
    EXPECT_EQ(a.withheld, b.withheld);
  }
}

// ---- Through the tool ------------------------------------------------------------------------

std::string writeCase(const std::string& name, std::uint64_t seed, bool jump) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "radreg_checks";
  std::filesystem::create_directories(dir);
  std::ofstream sites(dir / "sites.yaml");
  sites << "radars:\n";
  char line[256];
  for (const Radar& r : kRadars) {
    std::snprintf(line, sizeof line,
                  "  - {id: %s, position_m: [%.1f, %.1f, %.1f], max_range_m: %.0f,\n"
                  "     sigma: {range_m: %.17g, azimuth_deg: %.17g, elevation_deg: %.17g}}\n",
                  r.id, r.x, r.y, r.z, kMaxRange, kSigmaRange, kSigmaAzimuthDeg,
                  kSigmaElevationDeg);
    sites << line;
  }
  std::string file = name;
  file += ".csv";
  const std::filesystem::path csv = dir / file;
  std::ofstream out(csv);
  out << "time_s,radar,range_m,azimuth_deg,elevation_deg,target\n";
  for (const Row& row : generate(seed, jump)) {
    std::snprintf(line, sizeof line, "%.17g,%s,%.17g,%.17g,%.17g,T%d\n", row.t,
                  kRadars[row.radar].id, row.range, row.azimuth / kDeg, row.elevation / kDeg,
                  row.target);
    out << line;
  }
  return csv.string();
}

nlohmann::json registerJson(const std::string& csv) {
  const std::string sites =
      (std::filesystem::temp_directory_path() / "radreg_checks" / "sites.yaml").string();
  const test::ToolResult r =
      test::runArgv({RADREG_TOOL, "register", "--sites", sites, csv, "--json"}, 120.0, "");
  EXPECT_EQ(r.status, 0) << r.out;
  const std::size_t start = r.out.find('{');
  return nlohmann::json::parse(r.out.substr(start == std::string::npos ? 0 : start));
}

TEST(NetworkChecks, RegisterNamesTheRadarWhoseBiasJumped) {
  const nlohmann::json jump = registerJson(writeCase("jump", 77, true));
  const nlohmann::json& net = jump.at("network");
  ASSERT_EQ(net.at("components").size(), 1u);
  EXPECT_EQ(net.at("components")[0].at("radars").size(), 4u);
  EXPECT_EQ(net.at("edges").size(), 6u);
  EXPECT_EQ(net.at("consistency").at("suspects"), nlohmann::json::array({"N3"}));
  EXPECT_EQ(net.at("withheld"), nlohmann::json::array({"N3"}));
  bool change = false;
  for (const auto& a : net.at("alarms"))
    if (a.at("kind") == "change") {
      change = true;
      EXPECT_NEAR(a.at("time_s").get<double>(), kJumpTime, 60.0);
    }
  EXPECT_TRUE(change);
  for (const auto& r : jump.at("radars")) {
    if (r.at("id") != "N3") continue;
    for (const auto& [k, v] : r.at("applied").items()) EXPECT_FALSE(v.get<bool>()) << k;
  }

  const nlohmann::json clean = registerJson(writeCase("clean", 77, false));
  EXPECT_TRUE(clean.at("network").at("alarms").empty()) << clean.at("network").dump();
  EXPECT_TRUE(clean.at("network").at("withheld").empty());
}

}  // namespace
}  // namespace radreg::pipeline
