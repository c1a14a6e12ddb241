// `radreg serve`: registration as a long-running service (docs/service.md). ASTERIX comes in
// over UDP, through the feed and reorder window `register --asterix --follow` uses; the
// estimate goes out every --publish-s seconds as CAT063 and over HTTP, and to --state.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "register.hpp"

namespace radreg::cli {

struct ServeArgs {
  /// The registration's options, as register takes them (the dynamic estimator, labels).
  RegisterArgs reg;
  std::vector<std::string> udp;
  std::string http = "127.0.0.1:8063", cat063, state, web, sac_sic = "0/1", compensated;
  double publish_s = 10.0;
  std::size_t max_queued = 65536, max_history = 2880, max_clients = 64, max_held = 100'000;
  std::size_t map_plots = 2000;
};

void addServeOptions(CLI::App& cmd, ServeArgs& args);
/// Runs until SIGTERM or SIGINT, then publishes and writes the state a last time and prints
/// the final estimate (the `register --json` document) on stdout. Throws InputError naming
/// the option for bad arguments or a socket that cannot be opened.
void runServe(ServeArgs args);

}  // namespace radreg::cli
