// `radreg serve` on loopback: a recording simulated by `radreg simulate` is played to it as UDP
// datagrams by scripts/asterix_replay.py (its own block walk, apart from pipeline/), and what it
// serves is checked against `register --asterix` on the same blocks: the estimate, every
// datagram counted, CAT063 decoded back, a restart after SIGKILL, the dashboard in Chromium.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "radreg/pipeline/cat063.hpp"
#include "tests/tool_runner.hpp"

namespace radreg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kTool = RADREG_TOOL;
const std::string kReplay = std::string(RADREG_SOURCE_DIR) + "/scripts/asterix_replay.py";
const std::string kScenario = std::string(RADREG_TEST_SCENARIO_DIR) + "/network-wgs84.yaml";
const std::string kChromium = "/usr/bin/chromium";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("radreg_serve_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// A UDP socket on a free loopback port (CAT063's listener).
class UdpListener {
 public:
  UdpListener() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t n = sizeof a;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
    port_ = ntohs(a.sin_port);
    timeval tv{0, 200000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~UdpListener() { close(fd_); }
  std::uint16_t port() const { return port_; }
  // Every datagram waiting now.
  std::vector<std::vector<std::uint8_t>> drain() {
    std::vector<std::vector<std::uint8_t>> out;
    std::vector<std::uint8_t> buf(65536);
    for (;;) {
      const ssize_t n = recv(fd_, buf.data(), buf.size(), 0);
      if (n <= 0) break;
      out.emplace_back(buf.begin(), buf.begin() + n);
    }
    return out;
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

struct HttpResponse {
  int status = 0;
  std::string body;
};

// GET `path` over a fresh connection (HTTP/1.0: the server closes after the answer).
HttpResponse httpGet(std::uint16_t port, const std::string& path,
                     const std::string& method = "GET") {
  HttpResponse r;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return r;
  }
  const std::string req = method + " " + path + " HTTP/1.0\r\nHost: localhost\r\n\r\n";
  send(fd, req.data(), req.size(), MSG_NOSIGNAL);
  std::string all;
  char buf[65536];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;)
    all.append(buf, static_cast<std::size_t>(n));
  close(fd);
  if (all.rfind("HTTP/1.", 0) == 0) r.status = std::stoi(all.substr(9, 3));
  const std::size_t body = all.find("\r\n\r\n");
  if (body != std::string::npos) r.body = all.substr(body + 4);
  return r;
}

// The first octets of the event stream: its header and the latest event.
std::string eventStreamStart(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string got;
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string req = "GET /api/events HTTP/1.1\r\nHost: localhost\r\n\r\n";
    send(fd, req.data(), req.size(), MSG_NOSIGNAL);
    timeval tv{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char buf[65536];
    // Until the first event has come whole.
    auto whole = [&] {
      const std::size_t at = got.find("event: estimate");
      return at != std::string::npos && got.find("\n\n", at) != std::string::npos;
    };
    while (!whole()) {
      const ssize_t n = recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      got.append(buf, static_cast<std::size_t>(n));
    }
  }
  close(fd);
  return got;
}

// `radreg serve` in the background, its stdout and stderr in files of `dir`.
class Serve {
 public:
  Serve(const fs::path& dir, std::vector<std::string> extra, const std::string& sites = kScenario)
      : dir_(dir) {
    std::vector<std::string> argv = {kTool,   "serve",       "--sites", sites,
                                     "--udp", "127.0.0.1:0", "--http",  "127.0.0.1:0"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, (dir / "serve.out").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, (dir / "serve.err").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const std::string& s : argv) args.push_back(const_cast<char*>(s.c_str()));
    args.push_back(nullptr);
    posix_spawn(&pid_, argv[0].c_str(), &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    // The ports it bound, from its first line on stderr.
    const std::regex line(R"(http://[^:]+:(\d+)/ ; ASTERIX on udp:(\d+))");
    for (int i = 0; i < 200 && !udp_; ++i) {
      std::smatch m;
      const std::string err = slurp(dir / "serve.err");
      if (std::regex_search(err, m, line)) {
        http_ = static_cast<std::uint16_t>(std::stoi(m[1]));
        udp_ = static_cast<std::uint16_t>(std::stoi(m[2]));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
  }
  ~Serve() {
    if (pid_ > 0) stop(SIGKILL);
  }
  bool up() const { return udp_ != 0; }
  std::uint16_t http() const { return http_; }
  std::string udp() const { return "127.0.0.1:" + std::to_string(udp_); }
  // Sends `sig` and waits: the exit status (-1 if killed by a signal).
  int stop(int sig) {
    kill(pid_, sig);
    int st = 0;
    waitpid(pid_, &st, 0);
    pid_ = 0;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  json finalDocument() const { return json::parse(slurp(dir_ / "serve.out")); }
  std::string err() const { return slurp(dir_ / "serve.err"); }

 private:
  fs::path dir_;
  pid_t pid_ = 0;
  std::uint16_t http_ = 0, udp_ = 0;
};

// Simulated recording of the scenario (600 s, four radars) and register's estimate on it, or
// on the blocks the replay sends between from_s and to_s (their times of day).
struct Recording {
  fs::path file;
  json reg;
};
Recording recording(const fs::path& dir) {
  Recording r;
  r.file = dir / "rec.ast";
  const ToolResult sim =
      runArgv({kTool, "simulate", kScenario, "--asterix", r.file.string(), "--labels"});
  EXPECT_EQ(sim.status, 0) << sim.out;
  return r;
}
json registerOn(const fs::path& file) {
  const ToolResult reg = runArgv({kTool, "register", "--sites", kScenario, "--asterix",
                                  file.string(), "--estimator", "dynamic", "--json"},
                                 120.0, (file.string() + ".json"));
  EXPECT_EQ(reg.status, 0) << reg.out;
  return json::parse(slurp(file.string() + ".json"));
}

ToolResult replay(const fs::path& file, const std::string& to, std::vector<std::string> extra) {
  std::vector<std::string> argv = {"/usr/bin/python3", kReplay, file.string(), to};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return runArgv(argv, 300.0);
}

// Every observable component of `got` within `sigmas` of `want`'s sigma.
void expectSameEstimate(const json& got, const json& want, double sigmas) {
  ASSERT_EQ(got["radars"].size(), want["radars"].size());
  for (std::size_t r = 0; r < want["radars"].size(); ++r) {
    const json &g = got["radars"][r], &w = want["radars"][r];
    for (const auto& [k, v] : w["estimate"].items()) {
      if (v.is_null()) continue;
      const double sigma = w["sigma"][k].get<double>();
      ASSERT_FALSE(g["estimate"][k].is_null()) << w["id"] << " " << k;
      EXPECT_LE(std::abs(g["estimate"][k].get<double>() - v.get<double>()), sigmas * sigma + 1e-12)
          << w["id"] << " " << k << ": serve " << g["estimate"][k] << ", register " << v
          << ", sigma " << sigma;
    }
  }
}

// The value of a Prometheus sample line `name ` in `text`.
double metric(const std::string& text, const std::string& name) {
  const std::size_t at = text.find("\n" + name + " ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + name.size() + 2));
}

// Waits until `ready()` or about `limit_s`.
template <class F>
bool waitFor(F ready, double limit_s) {
  for (int i = 0; i < static_cast<int>(limit_s * 20); ++i) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return ready();
}

TEST(Serve, ALoopbackReplayAt100xGivesRegistersEstimateCountsEveryDatagramAndSendsCat063) {
  const fs::path dir = scratch("loopback");
  const Recording rec = recording(dir);
  const json want = registerOn(rec.file);
  UdpListener cat063;
  const fs::path compensated = dir / "compensated.csv";
  Serve serve(dir,
              {"--publish-s", "0.5", "--cat063", "127.0.0.1:" + std::to_string(cat063.port()),
               "--state", (dir / "state.json").string(), "--compensated", compensated.string()});
  ASSERT_TRUE(serve.up()) << serve.err();
  const ToolResult sent = replay(rec.file, serve.udp(), {"--speed", "100"});
  ASSERT_EQ(sent.status, 0) << sent.out;
  const std::regex count(R"(sent (\d+) datagrams)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sent.out, m, count)) << sent.out;
  const double datagrams = std::stod(m[1]);
  // Every datagram counted, at the socket and at the decoder.
  std::string metrics;
  EXPECT_TRUE(waitFor(
      [&] {
        metrics = httpGet(serve.http(), "/metrics").body;
        return metric(metrics, "radreg_udp_datagrams_total") == datagrams &&
               metric(metrics, "radreg_datagrams_malformed_total") == 0.0;
      },
      10.0))
      << metrics;
  EXPECT_EQ(metric(metrics, "radreg_udp_dropped_total"), 0.0);
  const HttpResponse health = httpGet(serve.http(), "/api/health");
  EXPECT_EQ(health.status, 200) << health.body;
  EXPECT_EQ(json::parse(health.body)["status"], "ok");
  const json history = json::parse(httpGet(serve.http(), "/api/history").body);
  ASSERT_GE(history.size(), 3u);
  const std::int64_t last_seq = history.back()["seq"];
  EXPECT_EQ(
      json::parse(httpGet(serve.http(), "/api/history?after=" + std::to_string(last_seq - 1)).body)
          .size(),
      1u);
  // The event stream opens with the latest entry.
  const std::string events = eventStreamStart(serve.http());
  EXPECT_NE(events.find("text/event-stream"), std::string::npos) << events;
  EXPECT_NE(events.find("event: estimate\ndata: {\"seq\":" + std::to_string(last_seq)),
            std::string::npos)
      << events;
  ASSERT_EQ(serve.stop(SIGTERM), 0) << serve.err();

  // The estimate of register on the same blocks.
  const json got = serve.finalDocument();
  EXPECT_EQ(got["intake"]["received"], want["intake"]["received"]);
  EXPECT_EQ(got["intake"]["udp"]["decoded"].get<double>(), datagrams);
  expectSameEstimate(got, want, 0.1);
  // Every report in the compensated stream, under the reports format's header.
  std::ifstream rows(compensated);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "time_s,radar,range_m,azimuth_deg,elevation_deg,target");
  std::int64_t n = 0;
  while (std::getline(rows, line)) ++n;
  EXPECT_EQ(n, got["intake"]["received"].get<std::int64_t>());

  // The last CAT063 of each radar decodes to the final estimate, to the format's resolution.
  std::map<int, pipeline::asterix::Cat063Record> last;
  for (const auto& d : cat063.drain())
    for (const auto& r : pipeline::asterix::decodeCat063(d, "cat063"))
      last[r.sensor.sic] = r;  // in the order sent: the final publication's come last
  ASSERT_EQ(last.size(), 4u);
  const double range_lsb = 1852.0 / 128.0, angle_lsb_deg = 360.0 / 65536.0;
  for (const json& radar : got["radars"]) {
    // R1 .. R4: SAC/SIC 25/201 .. 25/204.
    const int sic = 200 + std::stoi(radar["id"].get<std::string>().substr(1));
    const auto& r = last.at(sic);
    SCOPED_TRACE(radar["id"].get<std::string>());
    if (radar["applied"]["range"].get<bool>()) {
      ASSERT_TRUE(r.psr_range.has_value());
      EXPECT_NEAR(r.psr_range->bias_m, radar["estimate"]["range_m"].get<double>(),
                  0.5 * range_lsb + 1e-9);
      EXPECT_NEAR(*r.psr_azimuth_rad * 180.0 / 3.14159265358979323846,
                  radar["estimate"]["azimuth_deg"].get<double>(), 0.5 * angle_lsb_deg + 1e-12);
      EXPECT_EQ(r.connection, pipeline::asterix::Connection::kOperational);
    } else {
      EXPECT_FALSE(r.psr_range.has_value());  // never sent as a value
    }
  }
}

TEST(Serve, AtTheRecordingsOwnRateTheEstimateIsRegistersOnTheSameBlocks) {
  const fs::path dir = scratch("real_rate");
  const Recording rec = recording(dir);
  Serve serve(dir, {"--publish-s", "2"});
  ASSERT_TRUE(serve.up()) << serve.err();
  // The recording from its start (5 s) to 35 s, at its own rate: its scans span 25 s.
  const fs::path sent_file = dir / "sent.ast";
  const ToolResult sent = replay(
      rec.file, serve.udp(), {"--speed", "1", "--to-s", "35", "--write-sent", sent_file.string()});
  ASSERT_EQ(sent.status, 0) << sent.out;
  // At its own rate: as long as the span of recording it sent.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sent.out, m, std::regex(R"(([\d.]+) s of the recording)")))
      << sent.out;
  EXPECT_GE(sent.seconds, std::stod(m[1]) - 0.1);
  EXPECT_GE(std::stod(m[1]), 25.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(serve.stop(SIGTERM), 0) << serve.err();
  const json want = registerOn(sent_file);
  const json got = serve.finalDocument();
  EXPECT_EQ(got["intake"]["received"], want["intake"]["received"]);
  expectSameEstimate(got, want, 0.1);
}

TEST(Serve, KilledDuringTrafficARestartWithTheSameStateContinues) {
  const fs::path dir = scratch("restart");
  const Recording rec = recording(dir);
  const json want = registerOn(rec.file);
  const std::string state = (dir / "state.json").string();
  double state_time = 0.0;
  std::int64_t state_received = 0;
  {
    // At 50x, a publication every 0.1 s is one every 5 s of report time.
    Serve first(dir, {"--publish-s", "0.1", "--state", state});
    ASSERT_TRUE(first.up()) << first.err();
    ASSERT_EQ(replay(rec.file, first.udp(), {"--speed", "50", "--to-s", "300"}).status, 0);
    // The traffic over and every datagram taken from the queue (a slow build, under a
    // sanitizer, takes a while), the last state written is what a crash now leaves.
    EXPECT_TRUE(waitFor(
        [&] {
          const std::string m = httpGet(first.http(), "/metrics").body;
          return metric(m, "radreg_udp_queued") == 0.0 &&
                 metric(m, "radreg_udp_datagrams_total") > 0.0;
        },
        60.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_TRUE(fs::exists(state));
    const json s = json::parse(slurp(state));
    state_time = s["last_time_s"].get<double>();
    state_received = s["counts"]["received"].get<std::int64_t>();
    // A state was written while traffic came. How far it lags the 300 s sent depends on the
    // build's speed: a write is due 0.1 s of wall time after the last, and a slow build (under
    // ASan: 170 s) may take the rest of the queue within that; what it lags is what is lost.
    EXPECT_GT(state_time, 0.0);
    EXPECT_EQ(first.stop(SIGKILL), -1);
  }
  Serve second(dir, {"--publish-s", "0.1", "--state", state});
  ASSERT_TRUE(second.up()) << second.err();
  EXPECT_NE(second.err().find("resumed from"), std::string::npos) << second.err();
  // Resumed: the estimate served before any new datagram is the state's.
  const json before = json::parse(httpGet(second.http(), "/api/estimate").body);
  EXPECT_EQ(before["intake"]["received"].get<std::int64_t>(), state_received);
  ASSERT_EQ(replay(rec.file, second.udp(), {"--speed", "50", "--from-s", "300"}).status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(second.stop(SIGTERM), 0) << second.err();
  const json got = second.finalDocument();
  // Nothing lost but what came after the state's time (up to the 300 s the first run was sent).
  const std::int64_t received = got["intake"]["received"].get<std::int64_t>();
  const std::int64_t total = want["intake"]["received"].get<std::int64_t>();
  EXPECT_GT(received, state_received);
  EXPECT_LE(received, total);
  // What came between the state's time and 300 s is lost: at the recording's mean rate (the
  // plots spread evenly over its 600 s), with half as much again for the scans' granularity.
  const double lost_max = 1.5 * (300.0 - state_time + 5.0) * static_cast<double>(total) / 600.0;
  EXPECT_GE(static_cast<double>(received), static_cast<double>(total) - lost_max)
      << "state at " << state_time << " s";
  // An estimate from all but a fraction f of the reports differs from the whole run's by a
  // zero-mean error of variance sigma^2 f / (1 - f) (nested subsets: the difference of their
  // variances); 4 of its sigmas bound it for each of the nine components (a 6e-5 chance each).
  const double f = static_cast<double>(total - received) / static_cast<double>(total);
  expectSameEstimate(got, want, std::max(0.05, 4.0 * std::sqrt(f / (1.0 - f))));
}

// network-4-bias-jump.yaml (R3's azimuth bias jumps by 0.3 deg at 300 s) with SAC/SICs: the
// network checks' alarm where people look, and R3's biases never sent.
TEST(Serve, AnAlarmShowsInHealthAndMetricsAndLeavesTheRadarsBiasesOutOfCat063) {
  const fs::path dir = scratch("alarm");
  const std::string jump =
      slurp(std::string(RADREG_TEST_SCENARIO_DIR) + "/network-4-bias-jump.yaml");
  const fs::path sites = dir / "jump.yaml";
  std::ofstream(sites) << std::regex_replace(jump, std::regex(R"(\n  - id: R(\d)\n)"),
                                             "\n  - id: R$1\n    sac_sic: [7, $1]\n");
  const fs::path rec = dir / "jump.ast";
  ASSERT_EQ(
      runArgv({kTool, "simulate", sites.string(), "--asterix", rec.string(), "--labels"}).status,
      0);
  UdpListener cat063;
  Serve serve(dir, {"--publish-s", "0.5", "--cat063", "127.0.0.1:" + std::to_string(cat063.port())},
              sites.string());
  ASSERT_TRUE(serve.up()) << serve.err();
  ASSERT_EQ(replay(rec, serve.udp(), {"--speed", "100"}).status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  const HttpResponse health = httpGet(serve.http(), "/api/health");
  EXPECT_EQ(health.status, 503);
  const json h = json::parse(health.body);
  EXPECT_EQ(h["status"], "degraded");
  bool named = false;
  for (const json& p : h["problems"])
    named = named || (p["radar"] == "R3" &&
                      p["reason"].get<std::string>().find("alarm") != std::string::npos);
  EXPECT_TRUE(named) << h.dump();
  const std::string metrics = httpGet(serve.http(), "/metrics").body;
  EXPECT_NE(metrics.find("radreg_radar_alarm{radar=\"R3\"} 1"), std::string::npos);
  EXPECT_NE(metrics.find("radreg_radar_alarm{radar=\"R2\"} 0"), std::string::npos);
  ASSERT_EQ(serve.stop(SIGTERM), 0);
  std::map<int, pipeline::asterix::Cat063Record> last;
  for (const auto& d : cat063.drain())
    for (const auto& r : pipeline::asterix::decodeCat063(d, "cat063")) last[r.sensor.sic] = r;
  ASSERT_EQ(last.size(), 4u);
  const auto& r3 = last.at(3);
  EXPECT_FALSE(r3.psr_range || r3.psr_azimuth_rad || r3.psr_elevation_rad);
  EXPECT_EQ(r3.connection, pipeline::asterix::Connection::kDegraded);
  EXPECT_TRUE(last.at(2).psr_azimuth_rad.has_value());
}

TEST(Serve, TheDashboardShowsTheEstimateInChromium) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " is not installed (scripts/setup.sh installs it)";
  const fs::path dir = scratch("browser");
  const Recording rec = recording(dir);
  Serve serve(dir, {"--publish-s", "0.2"});
  ASSERT_TRUE(serve.up()) << serve.err();
  ASSERT_EQ(replay(rec.file, serve.udp(), {"--speed", "200"}).status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const json estimate = json::parse(httpGet(serve.http(), "/api/estimate").body);
  const std::string url = "http://127.0.0.1:" + std::to_string(serve.http()) + "/";
  // Virtual time: the page's timers run ahead (its polls every second) while its fetches
  // really go to the service; the DOM and the screenshot are taken after 5 s of it.
  const std::vector<std::string> chromium = {kChromium,
                                             "--headless",
                                             "--no-sandbox",
                                             "--disable-gpu",
                                             "--virtual-time-budget=5000",
                                             "--window-size=1280,1700"};
  auto run = [&](const std::string& what) {
    std::vector<std::string> argv = chromium;
    argv.push_back(what);
    argv.push_back(url);
    return runArgv(argv, 90.0, what == "--dump-dom" ? (dir / "dom.html").string() : "");
  };
  const ToolResult dom = run("--dump-dom");
  ASSERT_EQ(dom.status, 0) << dom.out;
  const std::string page = slurp(dir / "dom.html");
  EXPECT_NE(page.find("data-ready=\"1\""), std::string::npos) << page.substr(0, 2000);
  for (const json& radar : estimate["radars"]) {
    const std::string id = radar["id"];
    EXPECT_NE(page.find("data-radar=\"" + id + "\""), std::string::npos) << id;
    EXPECT_NE(page.find(">" + id + "</text>"), std::string::npos) << id << " on the map";
  }
  // R2's range as the page shows it: metres to one decimal, as /api/estimate has it.
  std::ostringstream r2;
  r2.setf(std::ios::fixed);
  r2.precision(1);
  r2 << estimate["radars"][1]["estimate"]["range_m"].get<double>();
  EXPECT_NE(page.find(r2.str() + " ± "), std::string::npos) << r2.str();
  EXPECT_NE(page.find("class=\"badge ok\""), std::string::npos);
  // The screenshot, kept in the test's output folder.
  const fs::path shots = fs::path(RADREG_TEST_OUTPUT_DIR);
  fs::create_directories(shots);
  const fs::path png = shots / "dashboard.png";
  fs::remove(png);
  const ToolResult shot = run("--screenshot=" + png.string());
  ASSERT_EQ(shot.status, 0) << shot.out;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u);
  ASSERT_EQ(serve.stop(SIGTERM), 0);
}

// The state's folder gone (as a full disk would fail it): told in health and metrics, the
// service goes on, and the last write at SIGTERM fails the run (exit 3).
TEST(Serve, AStateThatCannotBeWrittenIsToldAndTheServiceGoesOn) {
  const fs::path dir = scratch("state_fails");
  const Recording rec = recording(dir);
  const fs::path gone = dir / "gone";
  fs::create_directories(gone);
  Serve serve(dir, {"--publish-s", "0.2", "--state", (gone / "state.json").string()});
  ASSERT_TRUE(serve.up()) << serve.err();
  fs::remove_all(gone);
  ASSERT_EQ(replay(rec.file, serve.udp(), {"--speed", "100", "--to-s", "200"}).status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const json h = json::parse(httpGet(serve.http(), "/api/health").body);
  EXPECT_EQ(h["status"], "degraded");
  EXPECT_NE(h.dump().find("--state not written"), std::string::npos) << h.dump();
  EXPECT_GE(metric(httpGet(serve.http(), "/metrics").body, "radreg_state_write_failures_total"),
            1.0);
  EXPECT_EQ(serve.stop(SIGTERM), 3) << serve.err();
  EXPECT_NE(serve.err().find("radreg serve: warning: "), std::string::npos) << serve.err();
}

TEST(Serve, HttpAnswersGetOnlyAndNothingButWhatItServes) {
  const fs::path dir = scratch("http");
  Serve serve(dir, {"--max-clients", "4"});
  ASSERT_TRUE(serve.up()) << serve.err();
  EXPECT_EQ(httpGet(serve.http(), "/api/estimate").status, 200);
  EXPECT_EQ(httpGet(serve.http(), "/api/health").status, 503);  // nothing observable yet
  EXPECT_EQ(json::parse(httpGet(serve.http(), "/api/health").body)["status"], "starting");
  EXPECT_EQ(httpGet(serve.http(), "/../../etc/passwd").status, 404);
  EXPECT_EQ(httpGet(serve.http(), "/api/estimate", "POST").status, 405);
  EXPECT_EQ(httpGet(serve.http(), "/").status, 200);
  // A header past the limit is refused, and the service goes on.
  const HttpResponse big = httpGet(serve.http(), "/?" + std::string(20000, 'x'));
  EXPECT_NE(big.status, 200);
  EXPECT_EQ(httpGet(serve.http(), "/metrics").status, 200);
  ASSERT_EQ(serve.stop(SIGINT), 0);
}

// Sends `n` copies of `payload` to ADDR:PORT (multicast looped back to this host); false when
// the host has no route for it.
bool sendTo(const std::string& address, std::uint16_t port,
            const std::vector<std::uint8_t>& payload, int n) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  const unsigned char loop = 1, ttl = 1;
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  inet_pton(AF_INET, address.c_str(), &a.sin_addr);
  bool ok = true;
  for (int i = 0; i < n && ok; ++i)
    ok = sendto(fd, payload.data(), payload.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a) ==
         static_cast<ssize_t>(payload.size());
  close(fd);
  return ok;
}

TEST(Serve, TakesSeveralSocketsAndJoinsAMulticastGroup) {
  const fs::path dir = scratch("multicast");
  Serve serve(dir, {"--udp", "239.255.77.1:0", "--publish-s", "0.2"});
  ASSERT_TRUE(serve.up()) << serve.err();
  std::smatch m;
  const std::string err = serve.err();
  ASSERT_TRUE(std::regex_search(err, m, std::regex(R"(udp:(\d+) udp:(\d+))"))) << err;
  const auto group_port = static_cast<std::uint16_t>(std::stoi(m[2]));
  // A CAT048 block of one plot of SAC/SIC 25/9, no radar of the sites: counted, decoded, not
  // used.
  const std::vector<std::uint8_t> block = {48,   0,    23,   0xF1, 0x91, 0x08, 0x19, 0x09,
                                           0x41, 0x6F, 0x60, 0xA0, 0x32, 0x00, 0x40, 0x00,
                                           0x3C, 0x65, 0x86, 0x01, 0x23, 0x04, 0xB0};
  ASSERT_TRUE(sendTo("127.0.0.1", static_cast<std::uint16_t>(std::stoi(m[1])), block, 10));
  if (!sendTo("239.255.77.1", group_port, block, 10))
    GTEST_SKIP() << "this host has no route for multicast (sendto 239.255.77.1 failed)";
  std::string metrics;
  EXPECT_TRUE(waitFor(
      [&] {
        metrics = httpGet(serve.http(), "/metrics").body;
        return metric(metrics, "radreg_udp_datagrams_total") == 20.0 &&
               metric(metrics, "radreg_records_total{outcome=\"plots\"}") == 20.0;
      },
      5.0))
      << metrics;
  ASSERT_EQ(serve.stop(SIGTERM), 0);
  EXPECT_EQ(serve.finalDocument()["intake"]["asterix"]["plots_rejected"]["unknown_source"], 20);
  EXPECT_EQ(metric(metrics, "radreg_records_total{outcome=\"plots_rejected.unknown_source\"}"),
            20.0);
}

TEST(Serve, BadArgumentsAreNamed) {
  const ToolResult bad = runArgv({kTool, "serve", "--sites", kScenario, "--udp", "localhost"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--udp"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("'localhost'"), std::string::npos) << bad.out;
  // A port already in use.
  const fs::path dir = scratch("in_use");
  Serve first(dir, {});
  ASSERT_TRUE(first.up());
  const ToolResult taken = runArgv(
      {kTool, "serve", "--sites", kScenario, "--udp", first.udp(), "--http", "127.0.0.1:0"});
  EXPECT_EQ(taken.status, 2) << taken.out;
  EXPECT_NE(taken.out.find("--udp: " + first.udp()), std::string::npos) << taken.out;
  const ToolResult publish =
      runArgv({kTool, "serve", "--sites", kScenario, "--udp", "127.0.0.1:0", "--publish-s", "0"});
  EXPECT_EQ(publish.status, 2);
  EXPECT_NE(publish.out.find("--publish-s"), std::string::npos) << publish.out;
}

}  // namespace
}  // namespace radreg::test
