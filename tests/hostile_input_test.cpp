// The tool against bad and hostile input: every case exits 2 within 5 s with a message that
// names the field, before any long work. Then outputs: no shell, atomic files, write errors.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_util.hpp"
#include "tool_runner.hpp"

namespace {

namespace fs = std::filesystem;
using radreg::test::runArgv;
using radreg::test::ToolResult;

const char* kBase = R"(name: hostile-base
period_s: 4
duration_s: 40
seed: 1
radars:
  - id: R1
    position_m: [-2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
  - id: R2
    position_m: [2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias: {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
targets:
  - {id: T1, position_m: [80000, 40000, 11000], speed_kmh: 900, course_deg: 100}
  - {id: T2, position_m: [-30000, 60000, 5000], speed_kmh: 700, course_deg: 200}
)";

const char* kBaseJson =
    R"({"name": "hostile-json", "period_s": 4, "duration_s": 40, "radars": [
{"id": "R1", "position_m": [-2500, 0, 0], "sigma": {"range_m": 50, "azimuth_deg": 0.3, "elevation_deg": 0.3}},
{"id": "R2", "position_m": [2500, 0, 0], "sigma": {"range_m": 50, "azimuth_deg": 0.3, "elevation_deg": 0.3}}],
"targets": [{"id": "T1", "position_m": [80000, 40000, 11000], "velocity_mps": [-250, 50, 0]}]})";

fs::path workDir() {
  const fs::path d = fs::temp_directory_path() / ("radreg_hostile_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "the base scenario has no '" << from << "'";
  else
    text.replace(at, from.size(), to);
  return text;
}

std::string writeText(const std::string& name, const std::string& text) {
  const fs::path p = workDir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

struct Case {
  std::string what;
  std::string scenario;           // text of the scenario file; empty: `args` say it all
  std::vector<std::string> args;  // after the tool; "@" is the scenario's path
  std::string fragment;           // must appear in the message
  std::string reports = {};       // text of the reports file "@csv" (register)
};

const std::string kCsvHeader = "time_s,radar,range_m,azimuth_deg,elevation_deg\n";

// `base` with SAC/SIC `a` for R1 and `b` for R2.
std::string withSacSic(const std::string& base, const std::string& a, const std::string& b) {
  std::string s = replaced(base, "  - id: R1\n", "  - id: R1\n    sac_sic: " + a + "\n");
  return replaced(s, "  - id: R2\n", "  - id: R2\n    sac_sic: " + b + "\n");
}

std::vector<Case> cases() {
  const std::string b = kBase;
  auto edit = [&](const std::string& from, const std::string& to) { return replaced(b, from, to); };
  const std::string r2 = "  - id: R2\n";
  const std::string t1 =
      "  - {id: T1, position_m: [80000, 40000, 11000], speed_kmh: 900, course_deg: 100}";
  std::vector<std::string> run1 = {"run", "@", "--runs", "1", "-q"};
  auto withArgs = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = run1;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  std::vector<Case> c = {
      // Sizes over the limits.
      {"duration 1e12", edit("duration_s: 40", "duration_s: 1e12"), run1, "duration_s: asks for"},
      {"duration 1e10", edit("duration_s: 40", "duration_s: 1e10"), run1, "duration_s: asks for"},
      {"radar period 1e-6", edit(r2, r2 + "    period_s: 1e-6\n"), run1, "radars[1].period_s"},
      {"clutter 1e6", edit(r2, r2 + "    clutter_per_scan: 1e6\n    max_range_m: 1e5\n"), run1,
       "radars[1].clutter_per_scan: must be at most"},
      {"runs 1e9", b, {"run", "@", "--runs", "1000000000"}, "--runs: must be in [1, 100000]"},
      {"runs 0", b, {"run", "@", "--runs", "0"}, "--runs"},
      {"runs x scans",
       edit("duration_s: 40", "duration_s: 4000"),
       {"run", "@", "--runs", "100000"},
       "run-scans"},
      {"threads -1", b, withArgs({"--threads", "-1"}), "--threads"},
      {"threads 1e5", b, withArgs({"--threads", "100000"}), "--threads"},
      {"generate grid too large",
       "",
       {"generate", "grid", "--radars", "500", "--targets", "100000", "--out", "g.yaml"},
       "--targets"},
      {"generate grid too long",
       "",
       {"generate", "grid", "--duration", "1e9", "--out", "g.yaml"},
       "--duration"},
      // YAML and JSON structure.
      {"non-scalar key", "? [a, b]\n: 1\n" + b, run1, "mapping key must be a plain name"},
      {"duplicate top key", b + "name: again\n", run1, "name: duplicate key 'name'"},
      {"duplicate nested key",
       edit("sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
            "sigma: {range_m: 50, range_m: 60, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2"),
       run1, "duplicate key 'range_m'"},
      {"second YAML document", b + "---\nname: second\n", run1, "more than one document"},
      {"JSON trailing text", std::string(kBaseJson) + " trailing", run1, "more than one document"},
      {"JSON second value", std::string(kBaseJson) + "\n" + kBaseJson, run1,
       "more than one document"},
      {"JSON duplicate key",
       replaced(kBaseJson, "\"period_s\": 4", "\"period_s\": 4, \"period_s\": 5"), run1,
       "duplicate key 'period_s'"},
      {"empty file", "", {"run", "@empty"}, "is empty"},
      {"not YAML", "{[", run1, "not valid YAML"},
      {"a list, not a mapping", "- 1\n- 2\n", run1, "must be a mapping"},
      {"scalar document", "42\n", run1, "must be a mapping"},
      {"unknown key", edit("seed: 1", "sead: 1"), run1, "unknown key 'sead'"},
      {"alias of itself", "a: &x [*x]\n" + b, run1, "nested deeper than"},
      {"alias of itself in a value", edit("name: hostile-base", "name: &x [*x]"), run1,
       "nested deeper than"},
      {"aliases that expand a billion times",
       "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
       "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, "
       "*c]\n"
       "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, "
       "*e]\n"
       "g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]\nh: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, "
       "*g]\n"
       "i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]\n" +
           b,
       run1, "more than"},
      {"deep nesting", std::string(100000, '[') + std::string(100000, ']'), run1, ""},
      // Physically meaningless values.
      {"bias azimuth 180.5", edit("azimuth_deg: -0.3", "azimuth_deg: 180.5"), run1,
       "radars[1].bias.azimuth_deg: must be in (-180, 180] deg"},
      {"bias azimuth -180", edit("azimuth_deg: -0.3", "azimuth_deg: -180"), run1,
       "bias.azimuth_deg"},
      {"bias elevation 90", edit("elevation_deg: 0.3}\ntargets", "elevation_deg: 90}\ntargets"),
       run1, "bias.elevation_deg: must be in (-90, 90)"},
      {"sigma elevation 90",
       edit("sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
            "sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 90}\n  - id: R2"),
       run1, "radars[0].sigma.elevation_deg"},
      {"sigma azimuth 200",
       edit("sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
            "sigma: {range_m: 50, azimuth_deg: 200, elevation_deg: 0.3}\n  - id: R2"),
       run1, "radars[0].sigma.azimuth_deg"},
      {"negative sigma", edit("range_m: 50, azimuth_deg: 0.3", "range_m: -50, azimuth_deg: 0.3"),
       run1, "sigma.range_m: must be > 0"},
      {"speed 20000 km/h", edit("speed_kmh: 900", "speed_kmh: 20000"), run1,
       "targets[0].velocity_mps: a speed of"},
      {"velocity 5 km/s", edit("speed_kmh: 900, course_deg: 100", "velocity_mps: [5000, 0, 0]"),
       run1, "more than any aircraft flies"},
      {"negative speed", edit("speed_kmh: 900", "speed_kmh: -1"), run1, "speed_kmh: must be >= 0"},
      {"infinite speed", edit("speed_kmh: 900", "speed_kmh: .inf"), run1, "must be finite"},
      {"random acceleration 500",
       edit(t1, t1.substr(0, t1.size() - 1) + ", random_acceleration_mps2: 500}"), run1,
       "random_acceleration_mps2: is more than an aircraft can pull"},
      {"turn too tight",
       edit(t1, t1.substr(0, t1.size() - 1) + ", turns: [{from_s: 1, to_s: 5, rate_deg_s: 30}]}"),
       run1, "turns[0].rate_deg_s"},
      {"overlapping turns",
       edit(t1, t1.substr(0, t1.size() - 1) + ", turns: [{from_s: 1, to_s: 9, rate_deg_s: 1}, "
                                              "{from_s: 5, to_s: 12, rate_deg_s: 1}]}"),
       run1, "turns[1].from_s"},
      {"control characters in name", edit("name: hostile-base", "name: \"evil\\e[31mred\""), run1,
       "name: must not contain control or direction characters (U+1B"},
      {"tab in radar id", edit("id: R1", "id: \"R\\t1\""), run1, "radars[0].id"},
      {"NaN position", edit("[-2500, 0, 0]", "[.nan, 0, 0]"), run1, "must be finite"},
      {"infinite bias", edit("range_m: 50, azimuth_deg: -0.3", "range_m: .inf, azimuth_deg: -0.3"),
       run1, "must be finite"},
      {"position 1e9 m", edit("[80000, 40000, 11000]", "[1e9, 40000, 11000]"), run1,
       "targets[0].position_m[0]"},
      {"survey error 1e8", edit(r2, r2 + "    survey_error_m: [1e8, 0, 0]\n"), run1,
       "survey_error_m[0]"},
      {"every radar a reference",
       replaced(edit("  - id: R1\n", "  - id: R1\n    reference: true\n"), r2,
                r2 + "    reference: true\n"),
       run1, "nothing is left to estimate"},
      {"reference with prior",
       edit(r2, r2 + "    reference: true\n    prior_sigma: {range_m: 1, azimuth_deg: 1, "
                     "elevation_deg: 1}\n"),
       run1, "cannot also have a prior_sigma"},
      {"bias change azimuth 400",
       edit(r2, r2 + "    bias_change: {time_s: 10, azimuth_deg: 400}\n"), run1,
       "radars[1].bias_change.azimuth_deg"},
      {"silent window backwards", edit(r2, r2 + "    silent: [{from_s: 20, to_s: 10}]\n"), run1,
       "silent[0].to_s"},
      {"clutter without coverage", edit(r2, r2 + "    clutter_per_scan: 3\n"), run1,
       "needs a finite max_range_m"},
      {"negative phase", edit(r2, r2 + "    phase_s: -1\n"), run1, "phase_s: must be >= 0"},
      {"detection probability 1.5", edit(r2, r2 + "    detection_probability: 1.5\n"), run1,
       "detection_probability: must be in (0, 1]"},
      {"min elevation 95", edit(r2, r2 + "    min_elevation_deg: 95\n"), run1,
       "min_elevation_deg: must be in [-90, 90)"},
      {"period 0", edit("period_s: 4", "period_s: 0"), run1, "period_s: must be > 0"},
      {"duration below period", edit("duration_s: 40", "duration_s: 1"), run1,
       "duration_s: must be >= period_s"},
      {"text for a number", edit("period_s: 4", "period_s: four"), run1,
       "period_s: must be a number"},
      {"seed -1 in file", edit("seed: 1", "seed: -1"), run1, "seed: must be a whole number"},
      {"seed 1.5 in file", edit("seed: 1", "seed: 1.5"), run1, "seed: must be a whole number"},
      {"missing sigma",
       edit("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
            "  - id: R2"),
       run1, "radars[0].sigma: is required"},
      {"radars not a list", edit("radars:\n", "radars: 3\nradarz:\n"), run1, "unknown key"},
      {"duplicate radar id", edit("id: R2", "id: R1"), run1, "duplicate id 'R1'"},
      {"duplicate target id", edit("id: T2", "id: T1"), run1, "duplicate id 'T1'"},
      {"velocity and speed",
       edit("speed_kmh: 900, course_deg: 100",
            "speed_kmh: 900, course_deg: 100, velocity_mps: [1, 1, 0]"),
       run1, "give either velocity_mps or speed_kmh"},
      {"one radar",
       edit("  - id: R2\n    position_m: [2500, 0, 0]\n    sigma: {range_m: 50, azimuth_deg: 0.3, "
            "elevation_deg: 0.3}\n    bias: {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}\n",
            ""),
       run1, "at least 2 radars"},
      // Options.
      {"seed -5", b, withArgs({"--seed", "-5"}), "--seed: must be a whole number"},
      {"seed text", b, withArgs({"--seed", "abc"}), "--seed"},
      {"seed over 2^64", b, withArgs({"--seed", "99999999999999999999999"}), "--seed"},
      {"process noise 1e20", b,
       withArgs({"--estimator", "dynamic", "--association", "truth", "--process-noise", "1e20"}),
       "--process-noise: must be in [0, 100]"},
      {"process noise 1e300", b,
       withArgs({"--estimator", "askf", "--association", "truth", "--process-noise", "1e300"}),
       "--process-noise"},
      {"process noise with pseudo", b, withArgs({"--process-noise", "0.5"}),
       "only the dynamic and askf estimators"},
      {"process noise scale with pseudo", b, withArgs({"--process-noise-scale", "2"}),
       "--process-noise-scale: only the dynamic"},
      {"process noise scale 1e9", b,
       withArgs(
           {"--estimator", "dynamic", "--association", "truth", "--process-noise-scale", "1e9"}),
       "--process-noise-scale: must be in [0, 1000]"},
      {"askf on track reports", b, withArgs({"--estimator", "askf"}), "--association truth"},
      {"bad fusion", b, withArgs({"--fusion", "bogus"}), "--fusion"},
      {"python that is not there", b, withArgs({"--python", "/nonexistent/python3"}),
       "--python: '/nonexistent/python3' is not a program that can be run"},
      {"bad association", b, withArgs({"--association", "bogus"}), "--association"},
      {"unknown option", b, withArgs({"--bogus"}), "--bogus"},
      {"out under /proc", b, withArgs({"--out", "/proc/radreg-x"}), "--out: cannot create"},
      {"out is a file", b, withArgs({"--out", "@"}), "exists and is not a directory"},
      {"out under a file", b, withArgs({"--out", "@/sub"}), "--out: cannot create"},
      {"scenario is a folder", "", {"run", "/tmp"}, "is a folder, not a scenario file"},
      {"scenario missing", "", {"run", "/nonexistent/radreg.yaml"}, "cannot open"},
      {"scenario is a device", "", {"run", "/dev/null"}, "is not a regular file"},
      {"bound of a bad scenario", edit("period_s: 4", "period_s: -4"), {"bound", "@"}, "period_s"},
      {"paper runs 0", "", {"paper", "--runs", "0", "--no-plots", "--out", "paper-x"}, "--runs"},
      {"generate into a folder", "", {"generate", "grid", "--out", "/tmp"}, "(a folder)"},
      {"prior_mean without prior_sigma", edit(r2, r2 + "    prior_mean: {range_m: 5}\n"), run1,
       "prior_mean: needs prior_sigma"},
      {"prior_mean azimuth out of range",
       edit(r2, r2 + "    prior_sigma: {range_m: 1, azimuth_deg: 1, elevation_deg: 1}\n"
                     "    prior_mean: {azimuth_deg: 200}\n"),
       run1, "prior_mean.azimuth_deg: must be in (-180, 180] deg"},
      // register's state files.
      {"state-in missing",
       b,
       {"register", "--sites", "@", "@csv", "--state-in", "/nonexistent/s.json"},
       "--state-in: '/nonexistent/s.json': cannot open the state file",
       kCsvHeader},
      {"state-in a folder",
       b,
       {"register", "--sites", "@", "@csv", "--state-in", "/tmp"},
       "is a folder, not a state file",
       kCsvHeader},
      {"state-in not a state",
       b,
       {"register", "--sites", "@", "@csv", "--state-in", "@"},
       "--state-in: ",
       kCsvHeader},
      {"state-in of reports",
       b,
       {"register", "--sites", "@", "@csv", "--state-in", "@csv"},
       "not a radreg state",
       kCsvHeader},
      {"prior-from not a state",
       b,
       {"register", "--sites", "@", "@csv", "--prior-from", "@csv"},
       "--prior-from: ",
       kCsvHeader},
      {"state-out under no folder",
       b,
       {"register", "--sites", "@", "@csv", "--state-out", "/nonexistent/dir/s.json"},
       "--state-out: '/nonexistent/dir/s.json' cannot be written",
       kCsvHeader},
      {"state-out a folder",
       b,
       {"register", "--sites", "@", "@csv", "--state-out", "/tmp"},
       "--state-out: '/tmp' exists and is not a regular file (a folder)",
       kCsvHeader},
      // ASTERIX in and out: the sites' SAC/SIC, malformed recordings, options that do not go.
      {"sac_sic out of range", edit(r2, r2 + "    sac_sic: [1, 300]\n"), run1,
       "radars[1].sac_sic[1]: must be a whole number 0 .. 255"},
      {"sac_sic given twice", withSacSic(b, "[1, 2]", "[1, 2]"), run1,
       "radars[1].sac_sic: radars[0] has it too"},
      {"asterix: sites without sac_sic",
       b,
       {"register", "--sites", "@", "--asterix", "@csv"},
       "radars[0].sac_sic: --asterix needs every radar's sac_sic",
       std::string("\x30\x00\x04\x00", 4)},
      {"asterix: a block shorter than its header",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv"},
       "byte 0: a CAT48 data block of length 2",
       std::string("\x30\x00\x02", 3)},
      {"asterix: a record cut inside an item",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv"},
       "CAT048 record 1: I048/140 needs 3 octet(s)",
       std::string("\x30\x00\x07\xc0\x01\x01\x41", 7)},
      {"asterix: an FSPEC past the UAP",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv"},
       "UAP does not have",
       std::string("\x15\x00\x0a\x01\x01\x01\x01\x01\x01\x80", 10)},
      {"asterix: empty file",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv"},
       "is empty",
       ""},
      {"asterix and a reports file",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "@csv", "--asterix", "@csv"},
       "give a reports CSV file (or -) or --asterix FILE",
       kCsvHeader},
      {"live asterix without its framing",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv", "--follow", "10"},
       "--asterix-framing: a live feed (--follow) cannot be detected",
       kCsvHeader},
      {"live asterix that is text",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "@csv", "--follow", "10", "--asterix-framing",
        "raw", "--estimator", "dynamic"},
       "the feed ended inside a data block that began at byte 0",
       kCsvHeader},
      {"simulate --asterix without sac_sic",
       b,
       {"simulate", "@", "--asterix", "out.ast"},
       "radars[0].sac_sic: an ASTERIX recording needs every radar's sac_sic"},
      {"simulate --asterix of cooperative targets on a flat frame",
       withSacSic(replaced(b, "course_deg: 100}", "course_deg: 100, reference: {sigma_m: 10}}"),
                  "[1, 1]", "[1, 2]"),
       {"simulate", "@", "--asterix", "out.ast"},
       "references: ADS-B positions are WGS-84"},
      {"simulate with no output",
       b,
       {"simulate", "@"},
       "--reports: give --reports FILE.csv, --asterix FILE, or both"},
      // WGS-84 sites.
      {"position_wgs84 latitude 91",
       replaced(b, "position_m: [-2500, 0, 0]",
                "position_wgs84: {lat_deg: 91, lon_deg: 0, height_m: 0}"),
       run1, "radars[0].position_wgs84.lat_deg: must be in [-90, 90], got 91"},
      // register: a sites file (the scenario) and a reports file.
      {"reports: text for a number",
       b,
       {"register", "--sites", "@", "@csv"},
       "csv:2: range_m: is not a number, got '9OOO'",
       kCsvHeader + "4,R1,9OOO,10,1\n"},
      {"reports: unknown radar",
       b,
       {"register", "--sites", "@", "@csv"},
       "radar: is not a radar of the sites file (R1, R2), got 'R7'",
       kCsvHeader + "4,R7,9000,10,1\n"},
      {"reports: out of time order",
       b,
       {"register", "--sites", "@", "@csv"},
       "csv:3: time_s: is before radar R1's previous report",
       kCsvHeader + "8,R1,9000,10,1\n4,R1,9000,10,1\n"},
      {"reports: unknown column",
       b,
       {"register", "--sites", "@", "@csv"},
       "unknown column",
       "time_s,radar,range,azimuth_deg,elevation_deg\n"},
      {"reports: too few fields",
       b,
       {"register", "--sites", "@", "@csv"},
       "has 4 fields, the header 5",
       kCsvHeader + "4,R1,9000,10\n"},
      {"reports: elevation 200",
       b,
       {"register", "--sites", "@", "@csv"},
       "elevation_deg: must be within +-180 deg, got '200'",
       kCsvHeader + "4,R1,9000,10,200\n"},
      {"reports: NaN time",
       b,
       {"register", "--sites", "@", "@csv"},
       "time_s: must be finite",
       kCsvHeader + "nan,R1,9000,10,1\n"},
      {"reports: empty file", b, {"register", "--sites", "@", "@csv"}, "the input is empty", ""},
      {"reports: missing", b, {"register", "--sites", "@", "/nonexistent/r.csv"}, "cannot open"},
      {"reports: a folder", b, {"register", "--sites", "@", "/tmp"}, "is a folder"},
      {"sites: one radar",
       "radars:\n  - {id: R1, position_m: [0, 0, 0], sigma: {range_m: 50, azimuth_deg: 0.1, "
       "elevation_deg: 0.1}}\n",
       {"register", "--sites", "@", "@csv"},
       "at least 2 radars",
       kCsvHeader},
      {"sites: unknown key",
       edit("seed: 1", "sead: 1"),
       {"register", "--sites", "@", "@csv"},
       "unknown key 'sead'",
       kCsvHeader},
      {"register: labels without a target column",
       b,
       {"register", "--sites", "@", "@csv", "--association", "labels"},
       "a target column in a reports CSV",
       kCsvHeader + "4,R1,9000,10,1\n"},
      {"register: askf is not offered",
       b,
       {"register", "--sites", "@", "@csv", "--estimator", "askf"},
       "--estimator",
       kCsvHeader + "4,R1,9000,10,1\n"},
      {"register: follow -1",
       b,
       {"register", "--sites", "@", "@csv", "--follow", "-1"},
       "--follow",
       kCsvHeader},
      {"register: process noise with pseudo",
       b,
       {"register", "--sites", "@", "@csv", "--process-noise", "2"},
       "--process-noise: only the dynamic",
       kCsvHeader},
      // Values no radar has: refused before they can make every report worthless.
      {"sigma range 1e300",
       edit("sigma: {range_m: 50, azimuth_deg: 0.3", "sigma: {range_m: 1e300, azimuth_deg: 0.3"),
       run1, "radars[0].sigma.range_m: must be in [1e-6, 1e4] m"},
      {"sigma azimuth 30 deg",
       edit("range_m: 50, azimuth_deg: 0.3", "range_m: 50, azimuth_deg: 30"), run1,
       "radars[0].sigma.azimuth_deg: must be in [5.7e-9, 11.46] deg"},
      {"prior_sigma 1e-300",
       edit(r2, r2 + "    prior_sigma: {range_m: 1e-300, azimuth_deg: 1, elevation_deg: 1}\n"),
       run1, "radars[1].prior_sigma.range: is 1e-300, below 0.001 of the radar's own scale"},
      {"register: sigma 1e300",
       edit("sigma: {range_m: 50, azimuth_deg: 0.3", "sigma: {range_m: 1e300, azimuth_deg: 0.3"),
       {"register", "--sites", "@", "@csv"},
       "radars[0].sigma.range_m: must be in",
       kCsvHeader},
      // Inputs that are not files: a FIFO with no writer would wait forever, a device is endless.
      {"reports: /dev/zero",
       b,
       {"register", "--sites", "@", "/dev/zero"},
       "'/dev/zero' is a character device, not a reports file"},
      {"asterix: /dev/urandom",
       withSacSic(b, "[1, 1]", "[1, 2]"),
       {"register", "--sites", "@", "--asterix", "/dev/urandom"},
       "'/dev/urandom' is a character device, not a recording file"},
      {"state-in: /dev/zero",
       b,
       {"register", "--sites", "@", "@csv", "--state-in", "/dev/zero"},
       "--state-in: '/dev/zero' is a character device, not a state file",
       kCsvHeader},
      {"reports: an endless line",
       b,
       {"register", "--sites", "@", "@csv"},
       "(header): is longer than 4096 characters",
       std::string(8u << 20, 'x')},
      {"reports: a row longer than the limit",
       b,
       {"register", "--sites", "@", "@csv"},
       "csv:2: (row): is longer than 4096 characters",
       kCsvHeader + std::string(5000, '1') + "\n"},
      // Outputs onto what is not a file: refused, and left as it was.
      {"state-out onto /dev/full",
       b,
       {"register", "--sites", "@", "@csv", "--state-out", "/dev/full"},
       "--state-out: '/dev/full' exists and is not a regular file (a character device)",
       kCsvHeader},
      {"simulate --reports onto /dev/null",
       b,
       {"simulate", "@", "--reports", "/dev/null"},
       "--reports: '/dev/null' exists and is not a regular file (a character device)"},
      {"generate onto /dev/null",
       "",
       {"generate", "grid", "--out", "/dev/null"},
       "--out: '/dev/null' exists and is not a regular file"},
      {"radar id with U+202E", edit("id: R1", "id: \"R\u202E1\""), run1,
       "radars[0].id: must not contain control or direction characters (U+202E"},
      {"radar id with U+0085", edit("id: R1", "id: \"R\u00851\""), run1, "(U+85"},
      {"JSON with a trailing comma",
       replaced(kBaseJson, "\"velocity_mps\": [-250, 50, 0]}]",
                "\"velocity_mps\": [-250, 50, 0],}]"),
       run1, "a comma before a closing bracket is not JSON"},
      {"JSON number in quotes", replaced(kBaseJson, "\"period_s\": 4", "\"period_s\": \"4\""), run1,
       "period_s: must be a number, not text in quotes"},
      {"generate: 3000 radars",
       "",
       {"generate", "grid", "--radars", "3000", "--out", "g.yaml"},
       "--radars: must be at most 512"},
      {"sweep: a value given twice",
       b,
       {"generate", "sweep", "@", "--param", "seed=1,1", "--out", "g.yaml"},
       "--param: two scenarios of the sweep would both be named"},
  };
  return c;
}

TEST(HostileInput, EveryCaseExitsTwoQuicklyNamingTheField) {
  const auto all = cases();
  ASSERT_GE(all.size(), 60u);
  int n = 0;
  for (const Case& c : all) {
    const std::string csv = writeText("case" + std::to_string(n) + ".csv", c.reports);
    const std::string path = writeText("case" + std::to_string(n++) + ".yaml", c.scenario);
    std::vector<std::string> argv = {RADREG_TOOL};
    for (const std::string& a : c.args) {
      if (a == "@csv")
        argv.push_back(csv);
      else if (a == "@" || a == "@empty")
        argv.push_back(path);
      else if (a.rfind("@/", 0) == 0)
        argv.push_back(path + a.substr(1));
      else if (a == "g.yaml" || a == "paper-x")
        argv.push_back((workDir() / a).string());
      else
        argv.push_back(a);
    }
    const ToolResult r = runArgv(argv, 20.0);
    EXPECT_EQ(r.status, 2) << c.what << "\n" << r.out;
    EXPECT_LT(r.seconds, 5.0) << c.what;
    EXPECT_NE(r.out.find(c.fragment), std::string::npos)
        << c.what << ": expected '" << c.fragment << "' in\n"
        << r.out;
    // One clear line, no internal error, nothing raw from the file reaching the terminal.
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << c.what << "\n" << r.out;
    EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << c.what;
  }
}

// What the mode bits say a node is (a file, a link, a FIFO, a device, a folder).
mode_t nodeType(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

// Every output option onto a FIFO, a link to a device, a folder and a link to a folder: exit 2
// before any work, and the node is still what it was (a rename would have replaced it).
TEST(HostileOutput, OutputsOntoNodesThatAreNotFilesAreRefusedAndLeftAsTheyWere) {
  const fs::path dir = workDir() / "nodes";
  fs::remove_all(dir);
  fs::create_directories(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_symlink("/dev/null", dir / "to-null");
  fs::create_symlink(dir / "folder", dir / "to-folder");
  const std::string sc = writeText("nodes.yaml", kBase);
  const std::string csv = writeText("nodes.csv", kCsvHeader);
  for (const char* node : {"fifo", "to-null", "folder", "to-folder"}) {
    const fs::path at = dir / node;
    const mode_t before = nodeType(at);
    ASSERT_NE(before, 0u) << node;
    const std::vector<std::vector<std::string>> commands = {
        {RADREG_TOOL, "register", "--sites", sc, csv, "--state-out", at.string()},
        {RADREG_TOOL, "simulate", sc, "--reports", at.string()},
        {RADREG_TOOL, "simulate", sc, "--asterix", at.string()},
        {RADREG_TOOL, "generate", "grid", "--radars", "3", "--targets", "4", "--out", at.string()}};
    for (const auto& argv : commands) {
      const ToolResult r = runArgv(argv, 20.0);
      EXPECT_EQ(r.status, 2) << node << " " << argv[1] << "\n" << r.out;
      EXPECT_LT(r.seconds, 5.0) << node << " " << argv[1];
      EXPECT_EQ(nodeType(at), before) << node << " changed type under " << argv[1];
    }
  }
  EXPECT_TRUE(fs::is_empty(dir / "folder"));
  // A link to a regular file is followed: the file gets the output, the link stays a link.
  std::ofstream(dir / "real.yaml") << "old";
  fs::create_symlink(dir / "real.yaml", dir / "to-real.yaml");
  const ToolResult r = runArgv({RADREG_TOOL, "generate", "grid", "--radars", "3", "--targets", "4",
                                "--out", (dir / "to-real.yaml").string()});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nodeType(dir / "to-real.yaml"), static_cast<mode_t>(S_IFLNK));
  EXPECT_GT(fs::file_size(dir / "real.yaml"), 100u);
  // An --out folder whose file names are taken by a folder: refused before the runs, nothing
  // of the run written.
  const fs::path out = dir / "out";
  fs::create_directories(out / "geometry.json");
  const ToolResult o =
      runArgv({RADREG_TOOL, "run", sc, "--runs", "2", "--out", out.string()}, 20.0);
  EXPECT_EQ(o.status, 2) << o.out;
  EXPECT_NE(o.out.find("geometry.json' exists and is not a regular file"), std::string::npos)
      << o.out;
  EXPECT_FALSE(fs::exists(out / "report.json"));
}

// Scenarios whose names would share a folder of a campaign's --out (two files a.yaml, and an
// a-2.yaml; one named like the campaign's own summary.csv) each get their own, and summary.csv
// quotes a name with a comma.
TEST(HostileOutput, CampaignFoldersAreDistinctAndItsSummaryIsValidCsv) {
  const fs::path dir = workDir() / "campaign-names";
  fs::remove_all(dir);
  for (const char* sub : {"x", "y", "z"}) fs::create_directories(dir / sub);
  const std::string named = replaced(kBase, "name: hostile-base", "name: \"odd, name\"");
  std::vector<std::string> files = {
      (dir / "x" / "a.yaml").string(), (dir / "y" / "a.yaml").string(),
      (dir / "z" / "a-2.yaml").string(), (dir / "z" / "summary.csv.yaml").string()};
  for (const std::string& f : files) std::ofstream(f) << named;
  std::vector<std::string> argv = {RADREG_TOOL, "campaign"};
  argv.insert(argv.end(), files.begin(), files.end());
  for (const char* a : {"--runs", "1", "--no-plot", "--out"}) argv.push_back(a);
  argv.push_back((dir / "out").string());
  const ToolResult r = runArgv(argv, 60.0);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"a", "a-2", "a-2-2", "summary.csv-2"})
    EXPECT_TRUE(fs::exists(dir / "out" / f / "report.json")) << f << "\n" << r.out;
  std::ifstream csv(dir / "out" / "summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(row.find(",\"odd, name\","), std::string::npos) << row;
}

// A FIFO given as an input path has no writer: it must be refused at once, not waited on.
TEST(HostileInput, AFifoInputIsRefusedAtOnce) {
  const fs::path fifo = workDir() / "in.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string sc = writeText("fifo.yaml", kBase);
  const std::string csv = writeText("fifo.csv", kCsvHeader);
  for (const std::vector<std::string>& argv :
       {std::vector<std::string>{RADREG_TOOL, "register", "--sites", sc, fifo.string()},
        std::vector<std::string>{RADREG_TOOL, "register", "--sites", sc, csv, "--state-in",
                                 fifo.string()}}) {
    const ToolResult r = runArgv(argv, 10.0);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_FALSE(r.timed_out);
    EXPECT_NE(r.out.find("is a FIFO"), std::string::npos) << r.out;
  }
}

// Values no radar measures (a range of 1e100 m, 1e12 m, beyond the radar's instrumented range)
// are counted apart and never reach the estimator: the estimate is that of the file without them.
TEST(HostileInput, ImplausibleReportsAreCountedAndDoNotMoveTheEstimate) {
  const std::string scenario = radreg::test::scenarioPath("paper-4.2-L5km.yaml");
  const fs::path clean = workDir() / "clean.csv";
  ToolResult r =
      runArgv({RADREG_TOOL, "simulate", scenario, "--labels", "--reports", clean.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(clean);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::stringstream rest;
  rest << in.rdbuf();
  // Three rows of the first report's time and radar, with absurd ranges.
  const auto comma = [&](int k) {
    std::size_t at = 0;
    for (int i = 0; i < k; ++i) at = first.find(',', at) + 1;
    return at;
  };
  const std::string lead = first.substr(0, comma(2)), tail = first.substr(comma(3));
  const std::string dirty_text = header + "\n" + first + "\n" + lead + "1e100," + tail + "\n" +
                                 lead + "1e12," + tail + "\n" + lead + "6e6," + tail + "\n" +
                                 rest.str();
  const std::string dirty = writeText("dirty.csv", dirty_text);
  const ToolResult a =
      runArgv({RADREG_TOOL, "register", "--sites", scenario, clean.string(), "--json"});
  const ToolResult b = runArgv({RADREG_TOOL, "register", "--sites", scenario, dirty, "--json"});
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_NE(b.out.find("\"rejected_implausible\": 3"), std::string::npos) << b.out;
  // The estimates are the same numbers: the first "radars" block onward, up to the intake.
  const auto radars = [](const std::string& s) {
    const auto from = s.find("\"radars\"");
    return s.substr(from, s.find("\"intake\"") - from);
  };
  EXPECT_EQ(radars(a.out), radars(b.out));
}

TEST(HostileInput, ScenarioErrorsCarryTheFileAndLine) {
  const std::string path =
      writeText("line.yaml", replaced(kBase, "azimuth_deg: -0.3", "azimuth_deg: 181"));
  const ToolResult r = runArgv({RADREG_TOOL, "run", path});
  EXPECT_EQ(r.status, 2);
  // validate() finds it after parsing; the line is the bias's.
  EXPECT_NE(r.out.find(path + ":12: radars[1].bias.azimuth_deg"), std::string::npos) << r.out;
}

// The paths a shell would split or run: each must be a plain path.
TEST(HostileOutput, NoTextReachesAShellAndOddPathsWork) {
  const fs::path dir = workDir() / "shell";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario = radreg::test::scenarioPath("paper-4.2-L5km.yaml");
  const std::string inject = (dir / "o/x'; touch PWNED; echo '").string();
  ToolResult r = runArgv({RADREG_TOOL, "run", scenario, "--runs", "1", "-q", "--out", inject});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists("PWNED"));
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  EXPECT_TRUE(fs::exists(fs::path(inject) / "map.png")) << r.out;
  for (const std::string name : {"sp ace", "quote\"d", "dol$lar", "back`tick`", "new\nline"}) {
    const fs::path out = dir / name;
    r = runArgv({RADREG_TOOL, "run", scenario, "--runs", "1", "-q", "--out", out.string()});
    EXPECT_EQ(r.status, 0) << name << "\n" << r.out;
    EXPECT_TRUE(fs::exists(out / "map.png")) << name << "\n" << r.out;
    EXPECT_TRUE(fs::exists(out / "report.json")) << name;
  }
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(HostileOutput, WriteErrorsExitNonZeroAndLeaveNoPartialFile) {
  const std::string scenario = radreg::test::scenarioPath("paper-4.2-L5km.yaml");
  // Standard output on a full disk.
  ToolResult r =
      runArgv({RADREG_TOOL, "run", scenario, "--runs", "1", "-q", "--json"}, 60.0, "/dev/full");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("standard output"), std::string::npos) << r.out;
  // A file-size limit makes report.json's write fail like a full disk: exit 3, nothing left.
  const fs::path dir = workDir() / "full";
  fs::remove_all(dir);
  r = runArgv({"/usr/bin/prlimit", "--fsize=2000", RADREG_TOOL, "run", scenario, "--runs", "1",
               "-q", "--no-map", "--out", dir.string()});
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir)) << "the folder this run made is removed again";
  // Into an existing folder: its earlier files stay whole and nothing is staged left over.
  fs::create_directories(dir);
  r = runArgv(
      {RADREG_TOOL, "run", scenario, "--runs", "1", "-q", "--no-map", "--out", dir.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  const auto before = listing(dir);
  const auto size = fs::file_size(dir / "report.json");
  r = runArgv({"/usr/bin/prlimit", "--fsize=2000", RADREG_TOOL, "run", scenario, "--runs", "2",
               "-q", "--no-map", "--out", dir.string()});
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(listing(dir), before);
  EXPECT_EQ(fs::file_size(dir / "report.json"), size);
}

TEST(HostileOutput, ARerunLeavesNoFileOfTheEarlierRun) {
  const std::string scenario = radreg::test::scenarioPath("association-small.yaml");
  const fs::path dir = workDir() / "rerun";
  fs::remove_all(dir);
  ToolResult r =
      runArgv({RADREG_TOOL, "run", scenario, "--runs", "1", "-q", "--out", dir.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "fused_picture.csv"));
  EXPECT_TRUE(fs::exists(dir / "map.png"));
  fs::path keep = dir / "notes.txt";  // not the tool's: left alone
  std::ofstream(keep) << "mine";
  // A synchronous scenario with the simulator's labels writes no fused picture, and no map.
  r = runArgv({RADREG_TOOL, "run", radreg::test::scenarioPath("paper-4.2-L5km.yaml"), "--runs", "1",
               "-q", "--association", "truth", "--no-map", "--out", dir.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"geometry.json", "notes.txt", "report.json",
                                                    "timeseries.csv"}));
}

TEST(HostileOutput, InterruptLeavesNoPartialFile) {
  // SIGINT at several moments of a run that writes its files: afterwards the folder holds
  // either nothing of this run or all of it, and no staging folder.
  const std::string scenario = radreg::test::scenarioPath("paper-4.2-L5km.yaml");
  for (int delay_ms : {50, 300, 700, 1200}) {
    const fs::path dir = workDir() / ("sigint" + std::to_string(delay_ms));
    fs::remove_all(dir);
    const ToolResult r =
        runArgv({RADREG_TOOL, "run", scenario, "--runs", "20", "-q", "--out", dir.string()}, 60.0,
                "", [delay_ms](pid_t pid) {
                  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
                  kill(pid, SIGINT);
                });
    if (r.status == 0) continue;  // finished before the signal
    EXPECT_EQ(r.signal, SIGINT) << delay_ms << " ms\n" << r.out;
    if (!fs::exists(dir)) continue;
    const auto names = listing(dir);
    for (const std::string& n : names)
      EXPECT_EQ(n.find(".radreg-"), std::string::npos) << delay_ms << " ms: " << n;
    if (!names.empty()) {
      EXPECT_TRUE(fs::exists(dir / "report.json")) << delay_ms;
      EXPECT_TRUE(fs::exists(dir / "timeseries.csv")) << delay_ms;
    }
  }
}

}  // namespace

// Inputs whose size is the attack, each run under a 512 MB address-space limit (prlimit's
// RLIMIT_AS, so that an allocation the limits should have prevented fails instead of being
// served): each must be refused with exit 2 and a message, in under 5 s and under 512 MB of
// resident memory, never an abort, an "out of memory" or an exit 0 on a partial read. The
// sanitizers reserve terabytes of address space: the test needs an uninstrumented build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)  // GCC
#define RADREG_TEST_SANITIZED 1
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define RADREG_TEST_SANITIZED 1
#endif
#endif
TEST(HostileInput, SizeAttacksAreRefusedUnderA512MBAddressLimit) {
#ifdef RADREG_TEST_SANITIZED
  GTEST_SKIP() << "the sanitizers' shadow memory does not fit an address-space limit";
#endif
  const std::string prlimit = "/usr/bin/prlimit";
  if (!fs::exists(prlimit)) GTEST_SKIP() << prlimit << " (util-linux) is not installed";
  constexpr long kLimitBytes = 512L << 20;
  const std::string sites = writeText("size.yaml", kBase);
  const std::string asterix_sites =
      writeText("size_ast.yaml", withSacSic(kBase, "[1, 1]", "[1, 2]"));
  // A reports file and a state to start from, written by the tool itself.
  const std::string csv = (workDir() / "size.csv").string(),
                    state = (workDir() / "size_state.json").string();
  ASSERT_EQ(runArgv({RADREG_TOOL, "simulate", sites, "--labels", "--reports", csv}).status, 0);
  ASSERT_EQ(
      runArgv({RADREG_TOOL, "register", "--sites", sites, csv, "--no-map", "--state-out", state})
          .status,
      0);
  std::string text;
  {
    std::ifstream in(state);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // 1. A valid state with 3e7 short values appended (60 MB of text, gigabytes as a tree).
  const auto close = text.rfind('}');
  ASSERT_NE(close, std::string::npos);
  std::string bomb = text.substr(0, close) + ", \"junk\": [0";
  bomb.reserve(bomb.size() + 60'000'010);
  for (int i = 1; i < 30'000'000; ++i) bomb += ",0";
  bomb += "]}\n";
  const std::string big_state = writeText("size_bomb.json", bomb);
  bomb.clear();
  bomb.shrink_to_fit();
  // 2. One CSV line of 200 MB.
  const std::string long_line = (workDir() / "size_line.csv").string();
  {
    std::ofstream out(long_line, std::ios::binary);
    const std::string chunk(1 << 20, 'a');
    for (int i = 0; i < 200; ++i) out << chunk;
  }
  // 3. 100 MB of CAT048 plots of a radar not in the sites file (every one counted, none used).
  const std::string ast = (workDir() / "size_one.ast").string(),
                    big_ast = (workDir() / "size_big.ast").string();
  const std::string other_sites =
      writeText("size_other.yaml", withSacSic(kBase, "[9, 1]", "[9, 2]"));
  ASSERT_EQ(runArgv({RADREG_TOOL, "simulate", other_sites, "--labels", "--asterix", ast}).status,
            0);
  {
    std::ifstream in(ast, std::ios::binary);
    const std::string one((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(one.empty());
    std::ofstream out(big_ast, std::ios::binary);
    for (std::size_t n = 0; n < (std::size_t{100} << 20); n += one.size()) out << one;
  }
  struct SizeCase {
    std::string what;
    std::vector<std::string> args;
    std::string fragment;
    int status = 2;
  };
  const std::vector<SizeCase> cases = {
      {"a state of 3e7 values",
       {"register", "--sites", sites, csv, "--no-map", "--state-in", big_state},
       "has more than 10000000 values"},
      {"a 200 MB line", {"register", "--sites", sites, long_line, "--no-map"}, "longer than"},
      // Well-formed: read through, every plot counted, nothing to register (exit 0).
      {"100 MB of plots of unknown radars",
       {"register", "--sites", asterix_sites, "--asterix", big_ast, "--no-map", "--estimator",
        "dynamic"},
       "of no radar of the sites",
       0},
  };
  for (const SizeCase& c : cases) {
    std::vector<std::string> argv = {prlimit, "--as=" + std::to_string(kLimitBytes), RADREG_TOOL};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const ToolResult r = runArgv(argv, 30.0);
    std::printf("%s: exit %d in %.2f s, %ld MB resident\n", c.what.c_str(), r.status, r.seconds,
                r.max_rss_kb / 1024);
    EXPECT_EQ(r.status, c.status) << c.what << "\n" << r.out;
    EXPECT_EQ(r.signal, 0) << c.what;
    EXPECT_LT(r.seconds, 5.0) << c.what;
    EXPECT_LT(r.max_rss_kb, 512L * 1024) << c.what;
    EXPECT_NE(r.out.find(c.fragment), std::string::npos) << c.what << "\n" << r.out;
    EXPECT_EQ(r.out.find("memory"), std::string::npos) << c.what << "\n" << r.out;
  }
  for (const std::string& p : {big_state, long_line, big_ast}) fs::remove(p);
}
