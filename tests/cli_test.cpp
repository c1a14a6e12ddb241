// The radreg tool as a user runs it: exit codes, messages, JSON, determinism across threads.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string>

#include "test_util.hpp"

namespace {

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr together
};

Result runTool(const std::string& args, bool merge_stderr = true) {
  const std::string cmd =
      std::string(RADREG_TOOL) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::filesystem::path tempDir() {
  auto d =
      std::filesystem::temp_directory_path() / ("radreg_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

std::string writeScenario(const std::string& name, const std::string& text) {
  const auto path = tempDir() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string paper(const char* name) { return radreg::test::scenarioPath(name); }

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "run ", "bound ", "paper ", "campaign "}) {
    const Result r = runTool(std::string(sub) + "--help");
    EXPECT_EQ(r.status, 0) << sub << r.out;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << r.out;
  }
  EXPECT_NE(runTool("run --help").out.find("--jacobian"), std::string::npos);
}

TEST(Cli, PlainWordsSayWhatWasEstimatedAndHowGood) {
  const Result r = runTool("run " + paper("paper-4.2-L5km.yaml") + " --runs 20 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"Estimated the range, azimuth and elevation biases", "Cramer-Rao bound",
                        "R2", "NEES", "position error"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, JsonHasTheDocumentedFieldsAndIsIdenticalForOneAndTwoThreads) {
  const std::string base = "run " + paper("paper-4.2-L3km.yaml") + " --runs 30 --json --quiet";
  const Result a = runTool(base + " --threads 1", false);
  const Result b = runTool(base + " --threads 2", false);
  ASSERT_EQ(a.status, 0);
  ASSERT_EQ(b.status, 0);
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["scenario"], "paper-4.2-L3km");
  EXPECT_EQ(j["runs"], 30);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["estimator"], "pseudo");
  EXPECT_EQ(j["jacobian"], "fused");
  ASSERT_EQ(j["radars"].size(), 2u);
  const auto& r2 = j["radars"][1];
  EXPECT_EQ(r2["id"], "R2");
  EXPECT_DOUBLE_EQ(r2["truth"]["range_m"].get<double>(), 50.0);
  EXPECT_NEAR(r2["truth"]["azimuth_deg"].get<double>(), -0.3, 1e-12);
  for (const char* k : {"mean_estimate", "rms_error"})
    for (const char* c : {"range_m", "azimuth_deg", "elevation_deg"})
      EXPECT_TRUE(r2[k][c].is_number()) << k << c;
  for (const char* k : {"rms_over_sigma", "crlb_over_sigma", "crlb_dynamic_over_sigma"})
    for (const char* c : {"range", "azimuth", "elevation"})
      EXPECT_TRUE(r2[k][c].is_number()) << k << c;
  EXPECT_EQ(j["nees"]["dof"], 6);
  EXPECT_TRUE(j["nees"]["mean"].is_number());
  EXPECT_EQ(j["nees"]["interval95"].size(), 2u);
}

// A motion model ten times too quiet for manoeuvring targets: the residuals say the estimate
// cannot be right. `register` reports it diverged, with the reason, and applies nothing.
TEST(Cli, ADivergedEstimateIsReportedWithItsReasonAndNotApplied) {
  const std::string sc = paper("paper-4.2-L1km-manoeuvring.yaml");
  const std::string csv = (tempDir() / "manoeuvring.csv").string();
  ASSERT_EQ(runTool("simulate " + sc + " --labels --reports " + csv).status, 0);
  const std::string base = "register --sites " + sc + " " + csv + " --estimator dynamic";
  const Result bad = runTool(base + " --process-noise 0.01 --json", false);
  ASSERT_EQ(bad.status, 0) << bad.out;
  const auto j = nlohmann::json::parse(bad.out);
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_NE(j["diverged"].get<std::string>().find("residual chi-square"), std::string::npos);
  for (const auto& r : j["radars"])
    for (const auto& [k, v] : r["applied"].items()) EXPECT_FALSE(v.get<bool>()) << k;
  const Result text = runTool(base + " --process-noise 0.01", false);
  EXPECT_NE(text.out.find("The estimate is not applied: "), std::string::npos) << text.out;
  // With the targets' true agility the same reports are fine.
  const Result good = runTool(base + " --process-noise 3 --json", false);
  EXPECT_EQ(nlohmann::json::parse(good.out)["status"], "observable") << good.out;
}

TEST(Cli, MeasuredJacobianIsSelectable) {
  const Result r = runTool(
      "run " + paper("paper-4.2-L5km.yaml") + " --runs 5 --json --jacobian measured", false);
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["jacobian"], "measured");
}

// One run each: the fields and the modes are what is checked (the estimators themselves in
// their own tests).
TEST(Cli, DynamicAndAskfEstimators) {
  const std::string base = "run " + paper("paper-4.2-L1km-manoeuvring.yaml") + " --runs 1 --json";
  for (const char* e : {"dynamic", "askf"}) {
    const Result r = runTool(base + " --association truth --estimator " + e, false);
    ASSERT_EQ(r.status, 0) << e;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["estimator"], e);
    EXPECT_NE(j["process_noise"].get<std::string>().find("matched"), std::string::npos);
    EXPECT_EQ(j.contains("motion_consistency"), std::string(e) == "dynamic");
  }
  const Result q =
      runTool(base + " --association truth --estimator dynamic --process-noise 0.5", false);
  ASSERT_EQ(q.status, 0);
  EXPECT_NE(nlohmann::json::parse(q.out)["process_noise"].get<std::string>().find("0.5 m/s^2"),
            std::string::npos);
  // Without labels the dynamic estimator takes the radars' plots with the front end's labels;
  // the ASKF takes labelled reports only, and says so.
  const Result a = runTool(base + " --estimator dynamic --json", false);
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_EQ(nlohmann::json::parse(a.out)["estimator"], "dynamic");
  const Result k = runTool(base + " --estimator askf");
  EXPECT_EQ(k.status, 2);
  EXPECT_NE(k.out.find("--association truth"), std::string::npos) << k.out;
  const Result n = runTool(base + " --association truth --estimator dynamic --process-noise -1");
  EXPECT_EQ(n.status, 2);
  EXPECT_NE(n.out.find("--process-noise"), std::string::npos) << n.out;
}

TEST(Cli, AssociationReportAndModes) {
  const std::string base = "run " + paper("association-small.yaml") + " --runs 2 --json --quiet";
  const Result r = runTool(base, false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["association"]["mode"], "estimated");  // the default
  ASSERT_EQ(j["association"]["pairs"].size(), 6u);
  EXPECT_EQ(j["association"]["pairs"][0]["radars"], nlohmann::json::array({"R1", "R2"}));
  for (const auto& p : j["association"]["pairs"]) {
    EXPECT_GE(p["precision"].get<double>(), 0.0);
    EXPECT_LE(p["recall"].get<double>(), 1.0);
  }
  EXPECT_TRUE(j["association"]["convergence_scans"].is_number());
  for (const char* k : {"gospa_before", "gospa_after", "duplicates_before", "duplicates_after"})
    EXPECT_TRUE(j["fused_picture"][k].is_number()) << k;
  EXPECT_EQ(nlohmann::json::parse(
                runTool(base + " --association nearest", false).out)["association"]["mode"],
            "nearest");
  const Result bad = runTool(base + " --association best");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--association"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("best"), std::string::npos) << bad.out;
}

TEST(Cli, BadScenarioExitsTwoNamingFileFieldAndValue) {
  std::ifstream in(paper("paper-4.2-L5km.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("range_m: 50, azimuth_deg: 0.3"), 29, "range_m: -5, azimuth_deg: 0.3");
  const std::string file = writeScenario("bad_sigma.yaml", text);
  const Result r = runTool("run " + file + " --runs 2");
  EXPECT_EQ(r.status, 2) << r.out;
  for (const char* s : {"bad_sigma.yaml", "radars[0].sigma.range_m", "'-5'"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, OtherBadInputExitsTwo) {
  const Result missing = runTool("run /nonexistent/s.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("/nonexistent/s.yaml"), std::string::npos) << missing.out;
  const Result bad_runs = runTool("run " + paper("paper-4.2-L5km.yaml") + " --runs 0");
  EXPECT_EQ(bad_runs.status, 2);
  EXPECT_NE(bad_runs.out.find("runs"), std::string::npos) << bad_runs.out;
  EXPECT_EQ(runTool("run " + paper("paper-4.2-L5km.yaml") + " --jacobian sideways").status, 2);
  EXPECT_EQ(runTool("frobnicate").status, 2);
  EXPECT_EQ(runTool("").status, 2);
}

TEST(Cli, CoLocatedRadarsRunAndReportUnobservable) {
  std::ifstream in(paper("paper-4.2-L5km.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("position_m: [-2500, 0, 0]"), 25, "position_m: [2500, 0, 0] ");
  const std::string file = writeScenario("colocated.yaml", text);
  const Result r = runTool("run " + file + " --runs 3 --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unobservable");
  EXPECT_TRUE(j["nees"]["mean"].is_null());
  for (const auto& radar : j["radars"])
    for (const char* c : {"range", "azimuth", "elevation"})
      EXPECT_EQ(radar["applied_fraction"][c], 0.0);
  const Result text_out = runTool("run " + file + " --runs 3");
  EXPECT_NE(text_out.out.find("not observable"), std::string::npos) << text_out.out;
}

TEST(Cli, BoundPrintsBothBounds) {
  const Result r = runTool("bound " + paper("paper-4.2-L1km.yaml") + " --json", false);
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["radars"][0]["crlb_over_sigma"]["range"].get<double>(), 1.95, 0.01);
  EXPECT_NEAR(j["radars"][0]["crlb_dynamic_over_sigma"]["range"].get<double>(), 0.110, 0.001);
}

// Each scenario's report in a campaign is byte for byte the report `run` gives for it.
TEST(Cli, ACampaignsReportsAreThoseOfRunInTheOrderGiven) {
  const std::vector<std::string> files = {
      paper("paper-4.3-L2km.yaml"), paper("association-small.yaml"), paper("paper-4.2-L1km.yaml")};
  std::string list;
  for (const auto& f : files) list += " " + f;
  const Result c = runTool("campaign" + list + " --runs 3 --threads 2 --json --quiet", false);
  ASSERT_EQ(c.status, 0) << c.out;
  const auto j = nlohmann::ordered_json::parse(c.out);
  ASSERT_EQ(j["scenarios"].size(), files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Result r = runTool("run " + files[i] + " --runs 3 --threads 1 --json --quiet", false);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(j["scenarios"][i].dump(2) + "\n", r.out) << files[i];
  }
  // The text: a line per scenario.
  const Result t = runTool("campaign" + list + " --runs 3 --quiet");
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_NE(t.out.find("paper-4.3-L2km"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("association-small"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("worst RMS / bound"), std::string::npos) << t.out;
}

TEST(Cli, ABadScenarioAmongACampaignsFilesStopsItBeforeAnyRun) {
  const std::string bad = writeScenario("bad-campaign.yaml", "name: x\nradars: [1, 2\n");
  const auto out = tempDir() / "campaign-bad";
  std::filesystem::remove_all(out);
  const Result r = runTool("campaign " + paper("paper-4.2-L1km.yaml") + " " + bad +
                           " --runs 2000 --quiet --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(bad), std::string::npos) << r.out;  // names the file
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written";
  // A scenario that parses but cannot be run with these options, named with its file.
  const Result t = runTool("campaign " + paper("paper-4.2-L1km.yaml") + " " +
                           paper("clock-stationary.yaml") + " --runs 2 --quiet");
  EXPECT_EQ(t.status, 2) << t.out;
  EXPECT_NE(t.out.find("clock-stationary.yaml"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("time_offset_s"), std::string::npos) << t.out;
}

TEST(Cli, ACampaignsOutHoldsAFolderPerScenarioAndTheSummary) {
  const auto out = tempDir() / "campaign-out";
  std::filesystem::remove_all(out);
  // The same file twice: two folders.
  const std::string f = paper("paper-4.2-L2km.yaml");
  const Result r = runTool("campaign " + f + " " + f + " " + paper("network-4-short.yaml") +
                           " --runs 3 --association truth --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* folder : {"paper-4.2-L2km", "paper-4.2-L2km-2", "network-4-short"})
    for (const char* file : {"report.json", "timeseries.csv", "geometry.json"})
      EXPECT_TRUE(std::filesystem::exists(out / folder / file)) << folder << "/" << file;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.png"));
  std::ifstream csv(out / "summary.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("folder,scenario,estimator,runs,status,nees_mean", 0), 0u) << header;
  int rows = 0, network_rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    network_rows += line.rfind("network-4-short,", 0) == 0 ? 1 : 0;
  }
  // Two radars x 3 components twice, and the network's estimated components.
  const auto j = nlohmann::json::parse(std::ifstream(out / "network-4-short" / "report.json"));
  EXPECT_EQ(network_rows, j["nees"]["dof"].get<int>()) << j["nees"].dump();
  EXPECT_EQ(rows, 12 + network_rows);
}

// The sweep helper's files are scenarios a campaign takes, in the grid's order.
TEST(Cli, ASweepWritesAScenarioPerPointForACampaign) {
  const auto dir = tempDir() / "sweep";
  std::filesystem::remove_all(dir);
  const Result g = runTool("generate sweep " + paper("paper-4.2-L5km.yaml") +
                               " --param baseline_km=1:15:7 --out " + dir.string(),
                           false);
  ASSERT_EQ(g.status, 0) << g.out;
  std::istringstream files(g.out);
  std::vector<std::string> list;
  for (std::string line; std::getline(files, line);) list.push_back(line);
  ASSERT_EQ(list.size(), 3u) << g.out;
  EXPECT_EQ(list[1], (dir / "paper-4.2-L5km-baseline_km8.yaml").string());
  const Result c = runTool("campaign " + list[0] + " " + list[1] + " " + list[2] +
                               " --runs 2 --association truth --json --quiet",
                           false);
  ASSERT_EQ(c.status, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["scenarios"][2]["scenario"], "paper-4.2-L5km-baseline_km15");
  const Result bad = runTool("generate sweep " + paper("paper-4.2-L5km.yaml") +
                             " --param R7.bias_range_m=1 --out " + dir.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("R7"), std::string::npos) << bad.out;
}

TEST(Cli, PaperWritesTablesAndSeries) {
  const auto out = tempDir() / "paper";
  const Result r = runTool("paper --runs 3 --no-plots --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out / "paper_table.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "paper_timeseries.csv"));
  std::ifstream table(out / "paper_table.csv");
  int lines = 0;
  for (std::string line; std::getline(table, line);) ++lines;
  EXPECT_EQ(lines, 1 + 2 * 6 * 3);  // header + case x baseline x component
}

}  // namespace

namespace {

TEST(Cli, SixtyFourRadarNetworkGivesIdenticalJsonForOneAndTwoThreads) {
  const auto file = (tempDir() / "grid64.yaml").string();
  const Result g = runTool("generate grid --radars 64 --targets 300 --duration 40 --out " + file);
  ASSERT_EQ(g.status, 0) << g.out;
  const std::string base = "run " + file + " --runs 3 --json --quiet --fusion graph";
  const Result a = runTool(base + " --threads 1", false);
  const Result b = runTool(base + " --threads 2", false);
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["radars"].size(), 64u);
  EXPECT_EQ(j["fusion"], "graph");
  EXPECT_TRUE(j.contains("components"));
  EXPECT_TRUE(j.contains("consistency"));
}

TEST(Cli, NetworkBadInputRunsToAClearReport) {
  // A radar with no common targets: its own component, reported unobservable.
  std::ifstream in(paper("network-4.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string lonely = text;
  lonely.replace(lonely.find("targets:"), 8,
                 "  - id: R5\n    position_m: [900000, 900000, 0]\n"
                 "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
                 "    max_range_m: 100000\ntargets:");
  const Result r =
      runTool("run " + writeScenario("lonely.yaml", lonely) + " --runs 3 --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["components"].size(), 2u);
  EXPECT_EQ(j["components"][1]["radars"][0], "R5");
  EXPECT_FALSE(j["components"][1]["observable"]);
  EXPECT_TRUE(j["components"][0]["observable"]);
  EXPECT_EQ(j["radars"][4]["applied_fraction"]["range"], 0.0);
  EXPECT_NE(j["warnings"].dump().find("R5 shares no target"), std::string::npos) << j["warnings"];

  // A reference radar that is also given a prior: exit 2, naming the radar.
  std::string both = text;
  both.replace(both.find("    detection_probability: 0.9"), 30,
               "    detection_probability: 0.9\n    reference: true\n"
               "    prior_sigma: {range_m: 10, azimuth_deg: 0.1, elevation_deg: 0.1}");
  const Result b = runTool("run " + writeScenario("both.yaml", both) + " --runs 2");
  EXPECT_EQ(b.status, 2) << b.out;
  EXPECT_NE(b.out.find("radars[0].prior_sigma"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("reference"), std::string::npos) << b.out;

  // Two radars at the same site, and nothing observable: runs, says so.
  std::string same = text;
  same.replace(same.find("position_m: [20000, -20000, 0]"), 30, "position_m: [-20000, -20000, 0]");
  const Result s = runTool("run " + writeScenario("same.yaml", same) + " --runs 2 --json", false);
  EXPECT_EQ(s.status, 0) << s.out;
  EXPECT_NE(s.out.find("R1 and R2 are at the same site"), std::string::npos) << s.out;
  const Result c =
      runTool("run " + paper("colocated.yaml") + " --runs 2 --fusion graph --json", false);
  ASSERT_EQ(c.status, 0) << c.out;
  const auto jc = nlohmann::json::parse(c.out);
  EXPECT_EQ(jc["status"], "unobservable");
  EXPECT_FALSE(jc["components"][0]["observable"]);
}

}  // namespace

namespace {

TEST(Cli, OutWritesReportSeriesAndGeometry) {
  const auto out = tempDir() / "run_out";
  const Result r = runTool("run " + paper("network-4.yaml") + " --runs 2 --quiet --no-map --out " +
                           out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"report.json", "timeseries.csv", "geometry.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "geometry.json");
  const auto g = nlohmann::json::parse(in);
  EXPECT_EQ(g["radars"].size(), 4u);
  EXPECT_EQ(g["targets"].size(), 20u);
  EXPECT_DOUBLE_EQ(g["radars"][0]["max_range_m"].get<double>(), 200000.0);
}

// Splits a reports CSV at `t_s` (rows at or before it, and after it), each with the header.
void splitCsv(const std::string& csv, double t_s, const std::string& a, const std::string& b) {
  std::ifstream in(csv);
  std::ofstream first(a), second(b);
  std::string line;
  std::getline(in, line);
  first << line << "\n";
  second << line << "\n";
  while (std::getline(in, line)) (std::stod(line) <= t_s ? first : second) << line << "\n";
}

TEST(Cli, RegisterSavesItsStateAndAResumedRunEqualsTheWholeRun) {
  const auto dir = tempDir();
  const std::string csv = (dir / "all.csv").string(), a = (dir / "a.csv").string(),
                    b = (dir / "b.csv").string(), state = (dir / "state.json").string();
  for (const char* name : {"network-4-short-reference.yaml", "association-small.yaml"})
    for (const std::string extra : {"", " --estimator dynamic"}) {
      const bool labels = extra.empty() || std::string(name).find("network") == 0;
      if (!extra.empty() && !labels) continue;  // dynamic needs labels
      SCOPED_TRACE(std::string(name) + extra + (labels ? " labels" : " estimated"));
      ASSERT_EQ(
          runTool("simulate " + paper(name) + " --reports " + csv + (labels ? " --labels" : ""))
              .status,
          0);
      splitCsv(csv, 60.0, a, b);
      const std::string reg = "register --sites " + paper(name) + extra + " --json ";
      const Result whole = runTool(reg + csv, false);
      ASSERT_EQ(whole.status, 0) << whole.out;
      ASSERT_EQ(runTool(reg + a + " --state-out " + state, false).status, 0);
      const Result resumed = runTool(reg + b + " --state-in " + state, false);
      ASSERT_EQ(resumed.status, 0) << resumed.out;
      const auto w = nlohmann::json::parse(whole.out), r = nlohmann::json::parse(resumed.out);
      EXPECT_EQ(w["intake"], r["intake"]);
      for (std::size_t i = 0; i < w["radars"].size(); ++i) {
        EXPECT_EQ(w["radars"][i]["applied"], r["radars"][i]["applied"]);
        for (const char* k : {"range_m", "azimuth_deg", "elevation_deg"}) {
          const auto &e = w["radars"][i]["estimate"][k], &f = r["radars"][i]["estimate"][k];
          ASSERT_EQ(e.is_null(), f.is_null());
          if (e.is_null()) continue;
          const double sigma = w["radars"][i]["sigma"][k].get<double>();
          EXPECT_LE(std::abs(e.get<double>() - f.get<double>()), 1e-9 * std::max(sigma, 1e-300))
              << i << " " << k;
        }
      }
    }
  // A saved estimate seeds a new run; a state of another network, or a state with the other
  // option, is refused before any work.
  const std::string sites = paper("network-4-short-reference.yaml");
  ASSERT_EQ(runTool("simulate " + sites + " --reports " + csv + " --labels").status, 0);
  splitCsv(csv, 60.0, a, b);
  ASSERT_EQ(runTool("register --sites " + sites + " " + a + " --state-out " + state).status, 0);
  const Result seeded = runTool("register --sites " + sites + " " + b + " --prior-from " + state);
  EXPECT_EQ(seeded.status, 0) << seeded.out;
  const Result both = runTool("register --sites " + sites + " " + b + " --prior-from " + state +
                              " --state-in " + state);
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.out.find("not both"), std::string::npos) << both.out;
  const Result other = runTool("register --sites " + paper("paper-4.2-L5km.yaml") + " " + b +
                               " --state-in " + state);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.out.find("--state-in: state.sites: the state has 4 radars"), std::string::npos)
      << other.out;
  const Result nowhere = runTool("register --sites " + sites + " " + a + " --state-out " +
                                 (dir / "no" / "such" / "s.json").string());
  EXPECT_EQ(nowhere.status, 2);
  EXPECT_NE(nowhere.out.find("--state-out"), std::string::npos) << nowhere.out;
}

// The reports CSV `from` written to `to` `copies` times, each copy `shift_s` later.
void writeCopies(const std::string& from, const std::string& to, int copies, double shift_s) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  out << header << "\n";
  for (int copy = 0; copy < copies; ++copy)
    for (const std::string& row : rows) {
      const std::size_t comma = row.find(',');
      out << std::setprecision(17) << std::stod(row.substr(0, comma)) + shift_s * copy
          << row.substr(comma) << "\n";
    }
}

// Every estimate of `b` within `tolerance` of `a`'s sigmas of `a`'s estimate (a reference's,
// sigma 0, exactly).
void expectSameEstimates(const nlohmann::json& a, const nlohmann::json& b, double tolerance) {
  for (std::size_t r = 0; r < a["radars"].size(); ++r)
    for (const auto& [k, v] : a["radars"][r]["estimate"].items()) {
      if (v.is_null()) continue;
      const double sigma = a["radars"][r]["sigma"][k].get<double>();
      EXPECT_LE(std::abs(b["radars"][r]["estimate"][k].get<double>() - v.get<double>()),
                tolerance * sigma)
          << "radar " << r << " " << k;
    }
}

// The reports CSV `from` with every target label made text ("AC<n>-x"; empty stays empty).
void writeTextLabels(const std::string& from, const std::string& to) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    const std::size_t comma = line.rfind(',');
    const std::string label = line.substr(comma + 1);
    out << line.substr(0, comma + 1);
    if (!label.empty()) out << "AC" << label << "-x";
    out << "\n";
  }
}

// Reports whose targets are text labels (an aircraft's call sign), registered in two parts
// with the state between them, give the uninterrupted run: text labels are the same aircraft in
// both files (a 63-bit hash of the text, not a number given in order of appearance). For the
// pseudo and the dynamic estimator, with the labels and with estimated association; the
// network checks resume too.
TEST(Cli, AResumeWithTextLabelsEqualsTheWholeRun) {
  const auto dir = tempDir();
  const std::string sim = (dir / "sim.csv").string(), csv = (dir / "text.csv").string(),
                    a = (dir / "ta.csv").string(), b = (dir / "tb.csv").string(),
                    state = (dir / "tstate.json").string();
  const std::string sites = paper("network-4-short-reference.yaml");
  ASSERT_EQ(runTool("simulate " + sites + " --labels --reports " + sim).status, 0);
  writeTextLabels(sim, csv);
  splitCsv(csv, 60.0, a, b);
  for (const std::string extra : {"", " --estimator dynamic", " --association estimated",
                                  " --association estimated --estimator dynamic"}) {
    SCOPED_TRACE(extra);
    const std::string reg = "register --sites " + sites + extra + " --json ";
    const Result whole = runTool(reg + csv, false);
    ASSERT_EQ(whole.status, 0) << whole.out;
    ASSERT_EQ(runTool(reg + a + " --state-out " + state, false).status, 0);
    const Result resumed = runTool(reg + b + " --state-in " + state, false);
    ASSERT_EQ(resumed.status, 0) << resumed.out;
    const auto w = nlohmann::json::parse(whole.out), r = nlohmann::json::parse(resumed.out);
    EXPECT_EQ(w["intake"], r["intake"]);
    expectSameEstimates(w, r, 1e-9);
    for (std::size_t i = 0; i < w["radars"].size(); ++i)
      EXPECT_EQ(w["radars"][i]["applied"], r["radars"][i]["applied"]) << i;
    ASSERT_TRUE(w.contains("network"));
    EXPECT_EQ(w["network"]["alarms"], r["network"]["alarms"]);
    EXPECT_EQ(w["network"]["edges"].size(), r["network"]["edges"].size());
    EXPECT_EQ(w["network"]["withheld"], r["network"]["withheld"]);
  }
}

// The same labelled recording twice, the copy 604 s later (its targets back at their start 8 s
// after the end): a live feed (--follow) goes through the local trackers and the labels mode,
// which must not pair one radar's old, coasting track with another radar's new one by their
// shared label. It then agrees with the batch's direct path (before, azimuths 2.7 sigma apart).
TEST(Cli, AReplayedLabelledRecordingFollowedAgreesWithTheBatch) {
  const auto dir = tempDir();
  const std::string once = (dir / "once.csv").string(), twice = (dir / "twice.csv").string();
  const std::string sites = paper("paper-4.2-L5km.yaml");
  ASSERT_EQ(runTool("simulate " + sites + " --labels --seed 7 --reports " + once).status, 0);
  writeCopies(once, twice, 2, 604.0);
  const Result batch =
      runTool("register --sites " + sites + " " + twice + " --json --no-map", false);
  const Result live = runTool(
      "register --sites " + sites + " " + twice + " --json --no-map --follow 1000000", false);
  ASSERT_EQ(batch.status, 0) << batch.out;
  ASSERT_EQ(live.status, 0) << live.out;
  const auto a = nlohmann::json::parse(batch.out);
  const auto b = nlohmann::json::parse(live.out.substr(live.out.rfind("\n{") + 1));
  EXPECT_EQ(b["association"], "truth");
  ASSERT_EQ(b["status"], "observable") << b.dump();
  expectSameEstimates(a, b, 0.5);
}

// The same with the motion model: each label's targets jump back to their start, faster than
// any aircraft flies. The label's old target is retired and a new one starts (before, every
// target's filter took the jump and the estimate was diverged). The recording twice is the same
// information twice: the estimates equal one copy's.
TEST(Cli, AReplayedLabelledRecordingGivesTheMotionModelNewTargets) {
  const auto dir = tempDir();
  const std::string once = (dir / "once.csv").string(), twice = (dir / "twice.csv").string();
  const std::string sites = paper("network-4.yaml");
  ASSERT_EQ(runTool("simulate " + sites + " --labels --seed 5 --reports " + once).status, 0);
  writeCopies(once, twice, 2, 604.0);
  const std::string opts = " --json --no-map --estimator dynamic";
  const Result one = runTool("register --sites " + sites + " " + once + opts, false);
  const Result two = runTool("register --sites " + sites + " " + twice + opts, false);
  ASSERT_EQ(one.status, 0) << one.out;
  ASSERT_EQ(two.status, 0) << two.out;
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  ASSERT_EQ(a["status"], "observable") << a.dump();
  ASSERT_EQ(b["status"], "observable") << b.dump();
  expectSameEstimates(a, b, 0.5);
}

}  // namespace

// `radreg simulate` writes the reports a run uses, `radreg register` reads them through the same
// pipeline: on the shipped scenarios the estimates equal `radreg run --runs 1` (labels, and
// estimated association), up to the round-off of writing angles in degrees with 17 digits.
TEST(Cli, SimulateThenRegisterGivesTheEstimatesOfOneRun) {
  const auto dir = tempDir();
  for (const char* name : {"paper-4.2-L5km.yaml", "network-4-short.yaml", "association-small.yaml",
                           "network-4-short-reference.yaml"})
    for (const bool labels : {true, false}) {
      SCOPED_TRACE(std::string(name) + (labels ? " with labels" : " without labels"));
      const std::string csv = (dir / "reports.csv").string();
      const Result sim =
          runTool("simulate " + paper(name) + " --reports " + csv + (labels ? " --labels" : ""));
      ASSERT_EQ(sim.status, 0) << sim.out;
      const Result reg = runTool("register --sites " + paper(name) + " " + csv + " --json", false);
      ASSERT_EQ(reg.status, 0) << reg.out;
      const Result run = runTool("run " + paper(name) + " --runs 1 -q --json --association " +
                                     (labels ? "truth" : "estimated"),
                                 false);
      ASSERT_EQ(run.status, 0) << run.out;
      const auto r = nlohmann::json::parse(reg.out), m = nlohmann::json::parse(run.out);
      ASSERT_EQ(r["radars"].size(), m["radars"].size());
      for (std::size_t i = 0; i < r["radars"].size(); ++i)
        for (const char* k : {"range_m", "azimuth_deg", "elevation_deg"}) {
          const auto& e = r["radars"][i]["estimate"][k];
          const auto& t = m["radars"][i]["mean_estimate"][k];
          ASSERT_EQ(e.is_null(), t.is_null()) << i << " " << k;
          if (e.is_null()) continue;
          const double sigma = r["radars"][i]["sigma"][k].get<double>();
          EXPECT_LE(std::abs(e.get<double>() - t.get<double>()), 1e-8 * std::max(sigma, 1e-300))
              << i << " " << k;
        }
      std::ifstream rows(csv);
      std::string row;
      long n = -1;  // the header
      while (std::getline(rows, row)) ++n;
      EXPECT_EQ(r["intake"]["received"].get<long>(), n);
    }
}

// The same through an ASTERIX recording of the WGS-84 network: CAT048 plots (their elevation
// recovered from the 3-D height), CAT021 ADS-B of the cooperative target. The format's
// resolution (1/256 NM, 2^-16 turn, 25 ft, 1/128 s) adds a few percent of the noise's variance,
// so the estimates agree to a fraction of a sigma, not to round-off.
// The estimates registered from a recording of `scenario` are those of its first run, within
// half a sigma: the format's quantisation (1/256 NM, 2^-16 turn, 25 ft) is far below the noise.
// `options`: given to both register and run (the estimator).
void expectAsterixRoundTrip(const char* scenario, std::initializer_list<const char*> components,
                            const std::string& options = "") {
  const auto dir = tempDir();
  const std::string sc = paper(scenario), ast = (dir / "rec.ast").string();
  const Result sim = runTool("simulate " + sc + " --asterix " + ast + " --labels");
  ASSERT_EQ(sim.status, 0) << sim.out;
  const Result reg =
      runTool("register --sites " + sc + " --asterix " + ast + " --json" + options, false);
  ASSERT_EQ(reg.status, 0) << reg.out;
  const Result run =
      runTool("run " + sc + " --runs 1 -q --json --association truth" + options, false);
  ASSERT_EQ(run.status, 0) << run.out;
  const auto r = nlohmann::json::parse(reg.out), m = nlohmann::json::parse(run.out);
  const auto& a = r["intake"]["asterix"];
  EXPECT_GT(a["plots"].get<long>(), 5000);
  EXPECT_EQ(a["plots_used"], a["plots"]);
  EXPECT_GT(a["references_used"].get<long>(), 100);
  EXPECT_EQ(a["references_used"], a["adsb"]);
  EXPECT_EQ(r["intake"]["received"], a["plots"]);
  for (std::size_t i = 1; i < r["radars"].size(); ++i)
    for (const char* k : components) {
      // A gain or offset it does not estimate.
      if (!m["radars"][i]["mean_estimate"].contains(k)) continue;
      const double e = r["radars"][i]["estimate"][k].get<double>();
      const double t = m["radars"][i]["mean_estimate"][k].get<double>();
      const double sigma = r["radars"][i]["sigma"][k].get<double>();
      EXPECT_LE(std::abs(e - t), 0.5 * sigma) << scenario << " " << i << " " << k;
    }
}

// Three 2-D radars with the atmosphere estimated (docs/model.md sec. 22): the CSV's flight
// levels give run 0's estimates exactly, and a CAT048 recording (I048/090 only, 1/4 FL steps)
// within half a sigma; the atmosphere is an entry after the radars. With the association
// estimated, the atmosphere of one run comes out within 5 of its reported sigmas (scale 1 hPa
// and 1 K).
TEST(Cli, TwoDRadarsRegisterWithTheAtmosphereEstimated) {
  const auto dir = tempDir();
  const std::string sc = paper("ssr-3-flight-levels.yaml");
  const std::string csv = (dir / "r.csv").string(), ast = (dir / "r.ast").string();
  ASSERT_EQ(runTool("simulate " + sc + " --reports " + csv + " --labels").status, 0);
  ASSERT_EQ(runTool("simulate " + sc + " --asterix " + ast + " --labels").status, 0);
  const Result reg = runTool("register --sites " + sc + " " + csv + " --json", false);
  ASSERT_EQ(reg.status, 0) << reg.out;
  const Result rec = runTool("register --sites " + sc + " --asterix " + ast + " --json", false);
  ASSERT_EQ(rec.status, 0) << rec.out;
  // The map draws the radars only (not the atmosphere entry), with no elevation of theirs.
  const std::string out = (dir / "out").string();
  const Result mapped = runTool("register --sites " + sc + " --asterix " + ast + " --out " + out);
  ASSERT_EQ(mapped.status, 0) << mapped.out;
  EXPECT_TRUE(std::filesystem::exists(out + "/map.png"));
  std::ifstream geometry(out + "/geometry.json");
  EXPECT_EQ(nlohmann::json::parse(geometry)["radars"].size(), 3u);
  const Result run = runTool("run " + sc + " --runs 1 -q --json --association truth", false);
  ASSERT_EQ(run.status, 0) << run.out;
  const auto r = nlohmann::json::parse(reg.out), a = nlohmann::json::parse(rec.out),
             m = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["radars"].size(), 4u);
  EXPECT_EQ(r["radars"][3]["id"], "atmosphere");
  EXPECT_EQ(r["radars"][0]["measures"], "height");
  for (std::size_t i = 0; i < 4; ++i)
    for (const char* k : {"range_m", "azimuth_deg", "qnh_hpa", "temperature_offset_k"}) {
      if (!r["radars"][i]["estimate"].contains(k)) continue;
      const double e = r["radars"][i]["estimate"][k].get<double>();
      const double sigma = r["radars"][i]["sigma"][k].get<double>();
      EXPECT_LE(std::abs(e - m["radars"][i]["mean_estimate"][k].get<double>()), 1e-8 * sigma)
          << i << " " << k;
      EXPECT_LE(std::abs(e - a["radars"][i]["estimate"][k].get<double>()), 0.5 * sigma)
          << i << " " << k;
    }
  EXPECT_EQ(a["intake"]["asterix"]["plots_used"], a["intake"]["asterix"]["plots"]);
  // The covariance: one block over the 3 x 2 biases and the atmosphere, its diagonal the
  // sigmas; QNH and temperature are nearly one direction (-0.95 in this run).
  ASSERT_EQ(r["covariance"].size(), 1u);
  const auto& block = r["covariance"][0];
  ASSERT_EQ(block["components"].size(), 8u);
  EXPECT_EQ(block["components"][0], "S1.range_m");
  EXPECT_EQ(block["components"][7], "atmosphere.temperature_offset_k");
  for (std::size_t c = 0; c < 8; ++c) {
    const std::string name = block["components"][c].get<std::string>();
    const auto dot = name.find('.');
    const auto& radar = r["radars"][c / 2];
    EXPECT_EQ(radar["id"], name.substr(0, dot));
    EXPECT_NEAR(std::sqrt(block["matrix"][c][c].get<double>()),
                radar["sigma"][name.substr(dot + 1)].get<double>(), 1e-9)
        << name;
  }
  const double corr =
      block["matrix"][6][7].get<double>() /
      std::sqrt(block["matrix"][6][6].get<double>() * block["matrix"][7][7].get<double>());
  EXPECT_LT(corr, -0.8);
  const Result est = runTool("run " + sc + " --runs 1 -q --json", false);
  ASSERT_EQ(est.status, 0) << est.out;
  const auto atm = nlohmann::json::parse(est.out)["radars"][3];
  for (const auto& [k, ratio] :
       {std::pair{"qnh_hpa", "qnh"}, std::pair{"temperature_offset_k", "temperature_offset"}})
    EXPECT_LE(std::abs(atm["mean_estimate"][k].get<double>() - atm["truth"][k].get<double>()),
              5.0 * atm["reported_sigma_over_sigma"][ratio].get<double>())
        << k << ": " << atm.dump();
}

TEST(Cli, SimulateThenRegisterAnAsterixRecordingGivesTheEstimatesOfOneRun) {
  expectAsterixRoundTrip("network-wgs84.yaml", {"range_m", "azimuth_deg", "elevation_deg"});
}

TEST(Cli, RadarsThatReportHeightRegisterFromTheirAsterixHeights) {
  // R2-R4 report I048/110 as their measurement; their height bias is not estimated.
  expectAsterixRoundTrip("network-wgs84-height.yaml", {"range_m", "azimuth_deg"});
  const Result run =
      runTool("run " + paper("network-wgs84-height.yaml") + " --runs 1 -q --json", false);
  ASSERT_EQ(run.status, 0) << run.out;
  const auto m = nlohmann::json::parse(run.out);
  EXPECT_EQ(m["radars"][1]["measures"], "height");
  EXPECT_EQ(m["radars"][1]["estimated"], nlohmann::json::parse(R"(["range_m", "azimuth_deg"])"));
  EXPECT_TRUE(m["radars"][1]["truth"].contains("height_m"));
}

TEST(Cli, RangeGainsAreEstimatedAndReportedUnderTheirKey) {
  // R2 and R4 list range_gain in `estimate:`; R3 does not, and reports none.
  expectAsterixRoundTrip("network-wgs84-range-gain.yaml",
                         {"range_m", "azimuth_deg", "elevation_deg", "range_gain"});
  const Result run = runTool(
      "run " + paper("network-wgs84-range-gain.yaml") + " --runs 2 -q --json --association truth",
      false);
  ASSERT_EQ(run.status, 0) << run.out;
  const auto m = nlohmann::json::parse(run.out);
  EXPECT_EQ(m["radars"][1]["estimated"],
            nlohmann::json::parse(R"(["range_m", "azimuth_deg", "elevation_deg", "range_gain"])"));
  EXPECT_DOUBLE_EQ(m["radars"][1]["truth"]["range_gain"].get<double>(), 2e-4);
  EXPECT_TRUE(m["radars"][1]["crlb_over_sigma"].contains("range_gain"));
  EXPECT_FALSE(m["radars"][2]["truth"].contains("range_gain"));
  EXPECT_EQ(m["nees"]["dof"], 11);
  const Result text =
      runTool("run " + paper("network-wgs84-range-gain.yaml") + " --runs 2 -q --association truth");
  EXPECT_NE(text.out.find("range gain (ppm)     200.0"), std::string::npos) << text.out;
}

TEST(Cli, TimeOffsetsAreEstimatedByTheDynamicEstimatorAndReportedUnderTheirKey) {
  // R2 and R3 list time_offset_s; R2 also range_gain; R4 only range_gain. A recording stamps
  // the plots with the radars' clocks, and registers like the run.
  expectAsterixRoundTrip("network-wgs84-clock.yaml",
                         {"range_m", "azimuth_deg", "elevation_deg", "range_gain", "time_offset_s"},
                         " --estimator dynamic");
  const std::string sc = paper("network-wgs84-clock.yaml");
  const Result run =
      runTool("run " + sc + " --runs 2 -q --json --association truth --estimator dynamic", false);
  ASSERT_EQ(run.status, 0) << run.out;
  const auto m = nlohmann::json::parse(run.out);
  EXPECT_EQ(m["radars"][1]["estimated"],
            nlohmann::json::parse(R"(["range_m", "azimuth_deg", "elevation_deg", "range_gain",
                                      "time_offset_s"])"));
  EXPECT_DOUBLE_EQ(m["radars"][1]["truth"]["time_offset_s"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(m["radars"][2]["truth"]["time_offset_s"].get<double>(), -0.5);
  EXPECT_TRUE(m["radars"][2]["crlb_dynamic_over_sigma"]["time_offset"].is_number());
  EXPECT_TRUE(m["radars"][2]["crlb_over_sigma"]["time_offset"].is_null());  // static: unseen
  EXPECT_FALSE(m["radars"][3]["truth"].contains("time_offset_s"));
  EXPECT_EQ(m["nees"]["dof"], 13);
  // The dynamic estimator has no pair units: the radars it couples are one component (ASan
  // found the component list sized for two radars).
  ASSERT_EQ(m["components"].size(), 1u);
  EXPECT_EQ(m["components"][0]["radars"].size(), 4u);
  EXPECT_EQ(m["edges"].size(), 6u);
  const Result text = runTool("run " + sc + " --runs 2 -q --association truth --estimator dynamic");
  EXPECT_NE(text.out.find("time offset (ms)     500.0"), std::string::npos) << text.out;
  // The pseudo-measurements have no velocity: refused, naming the radar and what to use.
  const Result pseudo = runTool("run " + sc + " --runs 2");
  EXPECT_EQ(pseudo.status, 2);
  EXPECT_NE(pseudo.out.find("radars[1].estimate: lists time_offset_s"), std::string::npos)
      << pseudo.out;
  EXPECT_NE(pseudo.out.find("--estimator dynamic"), std::string::npos) << pseudo.out;
  // Targets at rest: the offset is reported unobservable in every run, the rest estimated.
  const Result still = runTool(
      "run " + paper("clock-stationary.yaml") + " --runs 2 -q --json --estimator dynamic", false);
  ASSERT_EQ(still.status, 0) << still.out;
  const auto j = nlohmann::json::parse(still.out);
  EXPECT_EQ(j["radars"][1]["observable_runs"]["time_offset"], 0.0);
  EXPECT_EQ(j["radars"][1]["observable_runs"]["range"], 2.0);
  EXPECT_EQ(j["final_status"]["partially-observable"], 2);
}

TEST(Cli, AFinalFramedRecordingReadsLikeTheRawOne) {
  const auto dir = tempDir();
  const std::string sc = paper("network-wgs84.yaml");
  const std::string raw = (dir / "rec.ast").string(), fin = (dir / "rec.astfin").string();
  ASSERT_EQ(runTool("simulate " + sc + " --asterix " + raw).status, 0);
  ASSERT_EQ(runTool("simulate " + sc + " --asterix " + fin + " --asterix-framing final").status, 0);
  EXPECT_GT(std::filesystem::file_size(fin), std::filesystem::file_size(raw));
  const Result a = runTool("register --sites " + sc + " --asterix " + raw + " --json", false);
  const Result b = runTool("register --sites " + sc + " --asterix " + fin + " --json", false);
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["intake"]["asterix"]["framing"], "raw");
  EXPECT_EQ(jb["intake"]["asterix"]["framing"], "final");
  EXPECT_GT(jb["intake"]["asterix"]["envelopes"].get<long>(), 0);
  EXPECT_EQ(ja["radars"], jb["radars"]);  // the same data, to the bit
  // Told the wrong framing, the reader names the envelope.
  const Result c =
      runTool("register --sites " + sc + " --asterix " + raw + " --asterix-framing final");
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.out.find("final envelope 0"), std::string::npos) << c.out;
}

// A recording as ATC recordings often come: its data blocks in UDP datagrams of a pcap capture
// (Ethernet, IPv4, one block per datagram, written here octet by octet). `register --asterix`
// on the capture gives the estimates of the recording itself, to the bit, and counts the
// capture's packets.
TEST(Cli, ACaptureOfTheRecordingRegistersLikeTheRecording) {
  const auto dir = tempDir();
  const std::string sc = paper("network-wgs84.yaml");
  const std::string raw = (dir / "rec.ast").string(), cap = (dir / "rec.pcap").string();
  ASSERT_EQ(runTool("simulate " + sc + " --asterix " + raw).status, 0);
  std::ifstream in(raw, std::ios::binary);
  const std::vector<unsigned char> ast((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  std::vector<unsigned char> pcap;
  auto le = [&](std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) pcap.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  auto be = [](std::vector<unsigned char>& b, unsigned v) {
    b.push_back(static_cast<unsigned char>(v >> 8));
    b.push_back(static_cast<unsigned char>(v));
  };
  le(0xA1B2C3D4u, 4), le(2, 2), le(4, 2), le(0, 4), le(0, 4), le(65535, 4), le(1, 4);
  int packets = 0;
  for (std::size_t pos = 0; pos < ast.size(); ++packets) {
    const std::size_t len = std::size_t{ast[pos + 1]} << 8 | ast[pos + 2];
    std::vector<unsigned char> f(12, 0x02);
    be(f, 0x0800);
    const std::size_t ip_len = 20 + 8 + len;
    f.insert(f.end(), {0x45, 0x00});
    be(f, static_cast<unsigned>(ip_len));
    f.insert(f.end(), {0x00, 0x01, 0x40, 0x00, 64, 17, 0x00, 0x00, 10, 0, 0, 1, 239, 0, 0, 1});
    be(f, 40000);
    be(f, 8600);
    be(f, static_cast<unsigned>(8 + len));
    be(f, 0);
    f.insert(f.end(), ast.begin() + static_cast<std::ptrdiff_t>(pos),
             ast.begin() + static_cast<std::ptrdiff_t>(pos + len));
    le(1766570400u + static_cast<std::uint32_t>(packets), 4), le(0, 4);
    le(static_cast<std::uint32_t>(f.size()), 4), le(static_cast<std::uint32_t>(f.size()), 4);
    pcap.insert(pcap.end(), f.begin(), f.end());
    pos += len;
  }
  std::ofstream(cap, std::ios::binary)
      .write(reinterpret_cast<const char*>(pcap.data()), static_cast<std::streamsize>(pcap.size()));
  const Result a = runTool("register --sites " + sc + " --asterix " + raw + " --json", false);
  const Result b = runTool("register --sites " + sc + " --asterix " + cap + " --json", false);
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["radars"], jb["radars"]);
  EXPECT_EQ(jb["intake"]["asterix"]["capture"]["packets"], packets);
  EXPECT_EQ(jb["intake"]["asterix"]["capture"]["udp"], packets);
  EXPECT_FALSE(ja["intake"]["asterix"].contains("capture"));
  const Result dump = runTool("asterix dump " + cap + " --json", false);
  ASSERT_EQ(dump.status, 0);
  EXPECT_NE(dump.out.find("\"packet\":" + std::to_string(packets) + ","), std::string::npos);
}

// `asterix dump`: every record at its byte offset with the values worked out by hand from the
// specifications (the CAT048 plot of asterix_test.cpp: SAC 25 SIC 201, 33502.75 s, 50 NM,
// 90 deg, 30000 ft, address 3C6586, track 0x123; a CAT034 north marker at 36000.5 s), absent
// items absent, and a block of another category named as skipped; the same records inside
// final envelopes, offset by the envelopes' headers.
TEST(Cli, AsterixDumpGivesEveryRecordAtItsOffset) {
  const auto dir = tempDir();
  const std::string raw = (dir / "dump.ast").string(), fin = (dir / "dump_final.ast").string();
  const std::vector<unsigned char> plot = {0x30, 0x00, 0x17, 0xF1, 0x91, 0x08, 0x19, 0xC9,
                                           0x41, 0x6F, 0x60, 0xA0, 0x32, 0x00, 0x40, 0x00,
                                           0x3C, 0x65, 0x86, 0x01, 0x23, 0x04, 0xB0};
  const std::vector<unsigned char> north = {0x22, 0x00, 0x0A, 0xE0, 0x19,
                                            0xC9, 0x01, 0x46, 0x50, 0x40};
  const std::vector<unsigned char> other = {0x3E, 0x00, 0x06, 0x80, 0x19, 0xC9};
  {
    std::ofstream out(raw, std::ios::binary);
    for (const auto* b : {&plot, &north, &other})
      out.write(reinterpret_cast<const char*>(b->data()), static_cast<std::streamsize>(b->size()));
  }
  {
    std::ofstream out(fin, std::ios::binary);
    for (const auto* b : {&plot, &north, &other}) {
      const std::size_t len = b->size() + 12;
      const unsigned char head[8] = {static_cast<unsigned char>(len >> 8),
                                     static_cast<unsigned char>(len & 0xFF),
                                     0,
                                     0,
                                     0,
                                     0,
                                     0,
                                     0};
      const unsigned char foot[4] = {0xA5, 0xA5, 0xA5, 0xA5};
      out.write(reinterpret_cast<const char*>(head), 8);
      out.write(reinterpret_cast<const char*>(b->data()), static_cast<std::streamsize>(b->size()));
      out.write(reinterpret_cast<const char*>(foot), 4);
    }
  }
  for (const auto& [file, shift] : {std::pair{raw, 0}, std::pair{fin, 8}}) {
    SCOPED_TRACE(file);
    const Result r = runTool("asterix dump " + file + " --json", false);
    ASSERT_EQ(r.status, 0) << r.out;
    std::istringstream lines(r.out);
    std::vector<nlohmann::json> j;
    for (std::string line; std::getline(lines, line);) j.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j[0]["offset"], 3 + shift);
    EXPECT_EQ(j[0]["category"], 48);
    EXPECT_EQ(j[0]["sac"], 25);
    EXPECT_EQ(j[0]["sic"], 201);
    EXPECT_EQ(j[0]["time_of_day_s"], 33502.75);
    EXPECT_EQ(j[0]["range_m"], 50.0 * 1852.0);
    EXPECT_EQ(j[0]["azimuth_deg"], 90.0);
    EXPECT_EQ(j[0]["height_m"], 30000.0 * 0.3048);
    EXPECT_EQ(j[0]["mode_s_address"], "3C6586");
    EXPECT_EQ(j[0]["track_number"], 0x123);
    EXPECT_FALSE(j[0].contains("flight_level"));  // no I048/090 in the record
    EXPECT_EQ(j[1]["offset"], 23 + 3 + 2 * shift + (shift ? 4 : 0));
    EXPECT_EQ(j[1]["category"], 34);
    EXPECT_EQ(j[1]["message_type"], 1);
    EXPECT_EQ(j[1]["time_of_day_s"], 36000.5);
    EXPECT_EQ(j[2]["category"], 62);
    EXPECT_EQ(j[2]["skipped"], "category not read");
  }
  const Result text = runTool("asterix dump " + raw, false);
  EXPECT_NE(text.out.find("mode_s_address=3C6586"), std::string::npos) << text.out;
  const Result bad = runTool("asterix dump " + (dir / "none.ast").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
}

// A well-formed recording with nothing radreg reads (here one CAT034 block) is not an error:
// the run ends with status no-data, the skipped blocks counted by category and a warning that
// names them, in a batch and on a live feed. Before, the batch run stopped naming the plots'
// own times, and the live one with "no ASTERIX record came".
TEST(Cli, ARecordingWithNothingToUseIsReportedWithItsCategories) {
  const auto dir = tempDir();
  const std::string rec = (dir / "cat062.ast").string();
  {
    std::ofstream out(rec, std::ios::binary);
    const char block[] = {0x3E, 0x00, 0x08, static_cast<char>(0x80), 0x19, static_cast<char>(0xC9),
                          0x01, 0x02};
    out.write(block, sizeof block);
  }
  const std::string sites = paper("network-wgs84.yaml");
  for (const std::string& how : {" --asterix " + rec,
                                 " --asterix - --asterix-framing raw --follow 100 --estimator "
                                 "dynamic < " +
                                     rec}) {
    SCOPED_TRACE(how);
    const Result r = runTool("register --sites " + sites + how + " --json --no-map", false);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(
        r.out.substr(r.out.rfind("\n{") == std::string::npos ? 0 : r.out.rfind("\n{") + 1));
    EXPECT_EQ(j["status"], "no-data");
    const auto& a = j["intake"]["asterix"];
    EXPECT_EQ(a["plots"], 0);
    EXPECT_EQ(a["other_blocks"], 1);
    EXPECT_EQ(a["categories"]["062"]["blocks"], 1);
    EXPECT_EQ(a["categories"]["062"]["octets"], 8);
    const Result text = runTool("register --sites " + sites + how + " --no-map");
    EXPECT_NE(text.out.find("warning"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("CAT062 1"), std::string::npos) << text.out;
  }
}

// The rows of the reports CSV `from`, reordered as a live feed may deliver them: each row at its
// time plus `delay_s` if it is radar `late`'s (a feed that lags), or, with `by_radar`, every
// row of one radar before the next radar's (a file sorted radar by radar).
void writeReordered(const std::string& from, const std::string& to, const std::string& late,
                    double delay_s, bool by_radar) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string header, line;
  std::getline(in, header);
  struct Row {
    double key;
    std::string radar, text;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const std::string radar = line.substr(a + 1, b - a - 1);
    rows.push_back({std::stod(line) + (radar == late ? delay_s : 0.0), radar, line});
  }
  std::stable_sort(rows.begin(), rows.end(), [&](const Row& x, const Row& y) {
    return by_radar ? x.radar < y.radar : x.key < y.key;
  });
  out << header << "\n";
  for (const Row& r : rows) out << r.text << "\n";
}

nlohmann::json lastJsonLine(const std::string& out) {
  const std::size_t at = out.rfind("\n{");
  return nlohmann::json::parse(at == std::string::npos ? out : out.substr(at + 1));
}

// A live feed (--follow) whose radar R2 lags 1.5 s gives, through the default 2 s reorder
// window, the estimate of the feed in time order, with nothing late; so does one where R2 lags
// 5 s, past the other radars' next scans, with a 6 s window, and a file sorted radar by radar
// with a window as long as the file. With the default window the latter's rows
// come too late, and are counted, not used.
TEST(Cli, TheReorderWindowPutsALaggingFeedBackInTimeOrder) {
  const auto dir = tempDir();
  const std::string sorted = (dir / "sorted.csv").string(), lag = (dir / "lag.csv").string(),
                    by_radar = (dir / "by_radar.csv").string();
  const std::string sites = paper("network-4-short-reference.yaml");
  ASSERT_EQ(runTool("simulate " + sites + " --labels --reports " + sorted).status, 0);
  const std::string lag5 = (dir / "lag5.csv").string();
  writeReordered(sorted, lag, "R2", 1.5, false);   // within its scan period (4 s)
  writeReordered(sorted, lag5, "R2", 5.0, false);  // past the next scans of the others
  writeReordered(sorted, by_radar, "", 0.0, true);
  const std::string reg = "register --sites " + sites + " --json --no-map --follow 1000000 ";
  const Result base = runTool(reg + sorted, false);
  ASSERT_EQ(base.status, 0) << base.out;
  const nlohmann::json b = lastJsonLine(base.out);
  EXPECT_EQ(b["intake"]["reorder"]["late"], 0);
  EXPECT_EQ(b["intake"]["reorder"]["reordered"], 0);
  for (const auto& [file, window] : std::vector<std::pair<std::string, std::string>>{
           {lag, ""}, {lag5, "6"}, {by_radar, "1e9"}}) {
    SCOPED_TRACE(file + " " + window);
    const Result r =
        runTool(reg + file + (window.empty() ? "" : " --max-latency-s " + window), false);
    ASSERT_EQ(r.status, 0) << r.out;
    const nlohmann::json j = lastJsonLine(r.out);
    EXPECT_EQ(j["intake"]["reorder"]["late"], 0);
    if (file != lag) {
      EXPECT_GT(j["intake"]["reorder"]["reordered"].get<long>(), 0);
    }
    EXPECT_EQ(j["intake"]["rejected_out_of_order"], 0);
    EXPECT_EQ(j["radars"], b["radars"]);  // bit for bit
    EXPECT_EQ(j["intake"]["estimator"], b["intake"]["estimator"]);
  }
  const Result short_window = runTool(reg + by_radar, false);
  ASSERT_EQ(short_window.status, 0) << short_window.out;
  const nlohmann::json s = lastJsonLine(short_window.out);
  EXPECT_GT(s["intake"]["reorder"]["late"].get<long>(), 0);
  EXPECT_EQ(s["intake"]["rejected_out_of_order"], s["intake"]["reorder"]["late"]);
  EXPECT_NE(runTool(reg + sorted + " --max-latency-s -1").out.find("--max-latency-s"),
            std::string::npos);
}

TEST(Cli, RegisterFollowsALiveFeed) {
  const auto dir = tempDir();
  const std::string csv = (dir / "feed.csv").string();
  ASSERT_EQ(runTool("simulate " + paper("paper-4.2-L5km.yaml") + " --reports " + csv).status, 0);
  // Standard input, an estimate every 100 s of report time: one JSON line each, then the last.
  const Result r = runTool(
      "register --sites " + paper("paper-4.2-L5km.yaml") + " - --follow 100 --json < " + csv,
      false);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  double last_t = 0.0;
  nlohmann::json j;
  while (std::getline(lines, line)) {
    j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("radars"));
    if (j.contains("time_s")) {
      EXPECT_GT(j["time_s"].get<double>(), last_t);
      last_t = j["time_s"].get<double>();
    }
    ++n;
  }
  EXPECT_GE(n, 6);  // 600 s of reports
  EXPECT_GE(last_t, 500.0);
  // Row by row, the final estimate is that of the whole file read at once.
  const Result whole =
      runTool("register --sites " + paper("paper-4.2-L5km.yaml") + " " + csv + " --json", false);
  ASSERT_EQ(whole.status, 0) << whole.out;
  EXPECT_EQ(j["radars"], nlohmann::json::parse(whole.out)["radars"]);
}

TEST(Cli, RegisterFollowsALiveAsterixFeed) {
  // A recording on standard input, block by block, raw and in final envelopes: an estimate
  // every 120 s of report time, and at the end that of the whole recording read at once.
  const auto dir = tempDir();
  const std::string sc = paper("network-wgs84.yaml");
  for (const char* framing : {"raw", "final"}) {
    SCOPED_TRACE(framing);
    const std::string ast = (dir / (std::string(framing) + ".ast")).string();
    ASSERT_EQ(
        runTool("simulate " + sc + " --asterix " + ast + " --asterix-framing " + framing).status,
        0);
    const std::string common = "register --sites " + sc + " --estimator dynamic --json";
    const Result r = runTool(
        common + " --asterix - --follow 120 --asterix-framing " + framing + " < " + ast, false);
    ASSERT_EQ(r.status, 0) << r.out;
    std::istringstream lines(r.out);
    std::string line;
    int n = 0;
    nlohmann::json j;
    while (std::getline(lines, line)) {
      j = nlohmann::json::parse(line);
      ++n;
    }
    EXPECT_GE(n, 5) << r.out;  // 600 s of plots
    const Result whole = runTool(common + " --asterix " + ast, false);
    ASSERT_EQ(whole.status, 0) << whole.out;
    const auto w = nlohmann::json::parse(whole.out);
    EXPECT_EQ(j["radars"], w["radars"]);
    EXPECT_EQ(j["intake"]["asterix"]["plots_used"], w["intake"]["asterix"]["plots_used"]);
    EXPECT_EQ(j["intake"]["asterix"]["references_used"], w["intake"]["asterix"]["references_used"]);
  }
  // Cut short inside a block: an error naming the byte, not a silent end.
  const std::string ast = (dir / "raw.ast").string(), cut = (dir / "cut.ast").string();
  {
    std::ifstream in(ast, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  }
  const Result c =
      runTool("register --sites " + sc +
              " --estimator dynamic --asterix - --follow 120 --asterix-framing raw < " + cut);
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.out.find("the feed ended inside a data block"), std::string::npos) << c.out;
  // Framing cannot be detected on a live feed; estimated association is refused.
  EXPECT_NE(
      runTool("register --sites " + sc + " --estimator dynamic --asterix - --follow 120 < " + ast)
          .out.find("give raw or final"),
      std::string::npos);
  EXPECT_NE(
      runTool("register --sites " + sc + " --asterix - --follow 120 --asterix-framing raw < " + ast)
          .out.find("--estimator dynamic"),
      std::string::npos);
}

// Ranges written in kilometres in the range_m column: every radar is named in a warning (on
// stderr and in the JSON's `warnings`), and the text says why the track reports were rejected.
TEST(Cli, RegisterWarnsOfValuesThatLookLikeAnotherUnit) {
  const auto dir = tempDir();
  const std::string sc = paper("network-4-short.yaml");
  const std::string csv = (dir / "m.csv").string(), km = (dir / "km.csv").string();
  ASSERT_EQ(runTool("simulate " + sc + " --reports " + csv).status, 0);
  std::ifstream in(csv);
  std::ofstream outf(km);
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("time_s,radar,range_m,", 0), 0u) << line;
  outf << line << "\n";
  while (std::getline(in, line)) {
    const auto a = line.find(',', line.find(',') + 1), b = line.find(',', a + 1);
    outf << line.substr(0, a + 1) << std::stod(line.substr(a + 1, b - a - 1)) / 1000.0
         << line.substr(b) << "\n";
  }
  outf.close();
  const Result j = runTool("register --sites " + sc + " " + km + " --json", false);
  ASSERT_EQ(j.status, 0) << j.out;
  const auto w = nlohmann::json::parse(j.out)["warnings"];
  ASSERT_EQ(w.size(), 4u) << j.out;
  for (const auto& x : w) EXPECT_NE(x.get<std::string>().find("range_m under"), std::string::npos);
  const Result t = runTool("register --sites " + sc + " " + km);
  EXPECT_NE(t.out.find("radreg: warning: " + km + ": radar R1: all "), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("near a radar's site, zenith or nadir"), std::string::npos) << t.out;
  const Result good = runTool("register --sites " + sc + " " + csv + " --json", false);
  EXPECT_FALSE(nlohmann::json::parse(good.out).contains("warnings"));
}

// --compensated writes the reports with the final estimate removed: registered again, they
// show no bias left (the additive model is linear in the reports); the 2-D radars keep their
// flight levels. A live feed cannot have it.
TEST(Cli, RegisterWritesTheCompensatedReports) {
  const auto dir = tempDir();
  const std::string sc = paper("ssr-3-flight-levels.yaml");
  const std::string csv = (dir / "c.csv").string(), comp = (dir / "comp.csv").string();
  ASSERT_EQ(runTool("simulate " + sc + " --reports " + csv + " --labels").status, 0);
  const Result first =
      runTool("register --sites " + sc + " " + csv + " --json --compensated " + comp, false);
  ASSERT_EQ(first.status, 0) << first.out;
  const Result again = runTool("register --sites " + sc + " " + comp + " --json", false);
  ASSERT_EQ(again.status, 0) << again.out;
  const auto f = nlohmann::json::parse(first.out), g = nlohmann::json::parse(again.out);
  for (std::size_t i = 0; i < 3; ++i)
    for (const char* k : {"range_m", "azimuth_deg"}) {
      EXPECT_TRUE(f["radars"][i]["applied"][k == std::string("range_m") ? "range" : "azimuth"]);
      EXPECT_LT(std::abs(g["radars"][i]["estimate"][k].get<double>()),
                0.01 * g["radars"][i]["sigma"][k].get<double>())
          << i << " " << k;
    }
  std::ifstream in(comp);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time_s,radar,range_m,azimuth_deg,flight_level,target");
  const Result live = runTool("register --sites " + sc + " " + csv + " --follow 10 --compensated " +
                              (dir / "x.csv").string());
  EXPECT_EQ(live.status, 2);
  EXPECT_NE(live.out.find("--compensated"), std::string::npos) << live.out;
}

TEST(Cli, RegisterWritesItsReportAndTimeSeries) {
  const auto dir = tempDir();
  const std::string csv = (dir / "reg.csv").string(), out = (dir / "reg-out").string();
  ASSERT_EQ(runTool("simulate " + paper("paper-4.2-L5km.yaml") + " --reports " + csv).status, 0);
  const Result r = runTool("register --sites " + paper("paper-4.2-L5km.yaml") + " " + csv +
                           " --window-s 200 --out " + out + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream series(out + "/timeseries.csv");
  std::string line;
  int rows = 0;
  while (std::getline(series, line)) {
    if (rows == 0) {  // every column with its unit
      EXPECT_EQ(line.rfind("time_s,R1_range_m,R1_azimuth_deg,R1_elevation_deg,R1_range_gain,", 0),
                0u)
          << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 1 + 150);  // the header, then one row per scan time
  std::ifstream report(out + "/report.json");
  const auto j = nlohmann::json::parse(report);
  EXPECT_EQ(j["window_s"], 200.0);
  EXPECT_GE(j["intake"]["window_replacements"].get<int>(), 3);
  // The map: the sites and a sample of the reports at their compensated positions.
  std::ifstream geometry(out + "/geometry.json");
  const auto g = nlohmann::json::parse(geometry);
  EXPECT_EQ(g["radars"].size(), 2u);
  EXPECT_GT(g["plots_m"].size(), 1000u);
  EXPECT_LE(g["plots_m"].size(), 8000u);
  EXPECT_TRUE(std::filesystem::exists(out + "/map.png"));
}
