#include "common.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>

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
sim::Scenario loadWatched(const std::string& path, const char* what, Load load) {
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

sim::Scenario loadSitesWatched(const std::string& path) {
  return loadWatched(path, "sites file", sim::loadSites);
}

}  // namespace radreg::cli
