#include "common.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

#include "radreg/sim/scenario_io.hpp"

namespace radreg::cli {
namespace {

constexpr unsigned kParseSeconds = 10;
char g_parse_message[512];
extern "C" void onParseTimeout(int) {
  const ssize_t n = static_cast<ssize_t>(std::strlen(g_parse_message));
  if (::write(STDERR_FILENO, g_parse_message, static_cast<std::size_t>(n)) < 0) {
  }
  ::_exit(kExitBadInput);
}

// Parses `path` with `load` under the watchdog; `what` names the kind of file.
template <typename Load>
auto loadWatched(const std::string& path, const char* what, Load load) {
  std::snprintf(g_parse_message, sizeof g_parse_message,
                "radreg: error: %.400s: (file): the %s was not parsed within %u s; it is not a "
                "%s\n",
                path.c_str(), what, kParseSeconds, what);
  std::signal(SIGALRM, onParseTimeout);
  struct Disarm {
    ~Disarm() { ::alarm(0); }
  } disarm;
  ::alarm(kParseSeconds);
  return load(path);
}

}  // namespace

std::string optionName(const std::string& field) {
  std::string out = "--" + field;
  for (char& c : out)
    if (c == '_') c = '-';
  return out;
}

InputError underOption(const InputError& e, const std::string& option) {
  const std::string what = e.what(), prefix = e.field() + ": ";
  return InputError(option, what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
}

sim::Scenario loadScenarioWatched(const std::string& path) {
  return loadWatched(path, "scenario file", sim::loadScenario);
}

pipeline::Sites loadSitesWatched(const std::string& path) {
  return loadWatched(path, "sites file", pipeline::loadSites);
}

sim::ProgressFn makeProgress(bool quiet, const std::string& label) {
  if (quiet || !isatty(fileno(stderr))) return {};
  auto mu = std::make_shared<std::mutex>();
  return [mu, label](int done, int total) {
    std::lock_guard<std::mutex> lock(*mu);
    std::fprintf(stderr, "\r%s: run %d/%d", label.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  };
}

sim::CampaignProgressFn makeCampaignProgress(bool quiet, const std::string& label) {
  if (quiet || !isatty(fileno(stderr))) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start, label](std::int64_t done, std::int64_t total) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r\033[K%s: run %lld/%lld", label.c_str(), static_cast<long long>(done),
                 static_cast<long long>(total));
    if (done > 0 && done < total) {
      const long left =
          std::lround(s * static_cast<double>(total - done) / static_cast<double>(done));
      std::fprintf(stderr, ", %ld:%02ld left", left / 60, left % 60);
    }
    if (done == total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  };
}

namespace {

// <prefix>/share/radreg when the tool runs installed as <prefix>/bin/radreg; empty otherwise.
std::filesystem::path installedDataDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto dir = exe.parent_path().parent_path() / RADREG_INSTALL_DATA_SUBDIR;
  return std::filesystem::exists(dir / "scenarios", ec) ? dir : std::filesystem::path{};
}

}  // namespace

DataFiles dataFiles() {
  const auto data = installedDataDir();
  if (data.empty())
    return {RADREG_SOURCE_SCENARIO_DIR, RADREG_SOURCE_PLOT_SCRIPT, RADREG_SOURCE_MAP_SCRIPT,
            RADREG_SOURCE_CAMPAIGN_SCRIPT, RADREG_SOURCE_WEB_DIR};
  return {(data / "scenarios").string(), (data / "plot_paper.py").string(),
          (data / "plot_map.py").string(), (data / "plot_campaign.py").string(),
          (data / "web").string()};
}

// CLI11 would wrap "-5" to 2^64 - 5: digits only.
std::uint64_t parseSeed(const std::string& text, const std::string& option) {
  const auto bad = [&] {
    return InputError(option, "must be a whole number in [0, 2^64 - 1], got '" + text + "'");
  };
  if (text.empty() || text.size() > 20) throw bad();
  unsigned long long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') throw bad();
    const auto d = static_cast<unsigned long long>(c - '0');
    if (v > (~0ULL - d) / 10) throw bad();
    v = v * 10 + d;
  }
  return v;
}

}  // namespace radreg::cli
