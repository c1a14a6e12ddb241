// The network side of `radreg serve` (docs/service.md): UDP sockets that take ASTERIX
// datagrams (unicast, or multicast groups joined) into a bounded queue, an HTTP server (the
// estimate, health, Prometheus metrics, a Server-Sent Events stream, the dashboard's files)
// and a UDP sender of CAT063. It serves what the registration publishes and knows nothing of
// estimates: the caller renders each Publication (cli/serve.cpp). One network thread runs
// every socket; the registration pops datagrams on its own thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radreg/pipeline/datagram_feed.hpp"

namespace radreg::service {

/// An IPv4 or IPv6 address and a port: "ADDR:PORT", "[V6ADDR]:PORT". Port 0 takes any free
/// port (the bound one is then told by Service::udpPorts() / httpPort()).
struct Endpoint {
  std::string address;
  std::uint16_t port = 0;
  /// Whether the address is a multicast group (224.0.0.0/4, ff00::/8): the socket binds the
  /// port and joins the group.
  bool multicast() const;
  std::string toString() const;
};
/// Parses "ADDR:PORT"; throws InputError naming `field` and the text for anything else.
Endpoint parseEndpoint(const std::string& text, const std::string& field);

struct ServiceOptions {
  /// ASTERIX in: one socket each (at least one).
  std::vector<Endpoint> udp;
  /// HTTP: default 127.0.0.1:8063, loopback only unless an address is given.
  Endpoint http{"127.0.0.1", 8063};
  /// Where CAT063 goes, one datagram per data block; none: not sent.
  std::optional<Endpoint> cat063;
  /// The dashboard's files (index.html, dashboard.js, dashboard.css); empty: no dashboard.
  std::string web_root;
  /// Datagrams waiting for the registration; past this they are dropped and counted
  /// (`dropped_queue_full`). Default 65536 (at most 64 MiB of 1 KiB datagrams).
  std::size_t max_queued = 65536;
  /// Publications kept for the dashboard's charts (/api/history); the oldest go first and are
  /// counted. Default 2880 (8 h at the default 10 s).
  std::size_t max_history = 2880;
  /// HTTP connections open at once, event streams included; past it one is refused (503) and
  /// counted. Default 64.
  std::size_t max_clients = 64;
  /// Throws InputError naming the option ("--udp", "--max-queued", ...).
  void validate() const;
};

/// What came in on the sockets.
struct IntakeCounts {
  std::int64_t datagrams = 0;
  std::int64_t octets = 0;
  std::int64_t dropped_queue_full = 0;  ///< the registration fell behind: not used
  std::int64_t receive_errors = 0;
  std::int64_t queued = 0;  ///< waiting now
};

/// What the service serves until the next publication, rendered by the caller.
struct Publication {
  std::string estimate_json;  ///< GET /api/estimate
  std::string health_json;    ///< GET /api/health (200 when healthy, else 503)
  bool healthy = true;
  std::string metrics;  ///< GET /metrics, Prometheus text; the service adds its own lines
  /// One JSON object, appended to GET /api/history (a JSON array; ?after=N: the entries of
  /// sequence past N) and sent on the event stream (GET /api/events) as an `estimate` event.
  std::string history_entry;
  std::int64_t sequence = 0;  ///< This publication's number, 1, 2, ...
  /// Data blocks of CAT063, sent to ServiceOptions::cat063 one block per datagram.
  std::vector<std::uint8_t> cat063;
};

class Service final : public pipeline::DatagramSource {
 public:
  /// Opens every socket (a port in use, an address this host does not have: InputError naming
  /// --udp, --http or --cat063 and the endpoint). Nothing is received before start().
  explicit Service(ServiceOptions options);
  ~Service() override;
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  /// Starts the network thread. `on_signal`, if given, is called on it at SIGTERM or SIGINT
  /// (after which pop() returns false once the queue is drained).
  void start(std::function<void(int)> on_signal = {});
  /// The next datagram, waiting for it; false once closed and drained. While it waits,
  /// `on_idle` (setIdle) is called every `every`, on the caller's thread.
  bool pop(pipeline::Datagram& datagram) override;
  /// What pop() does while no datagram comes (a publication when the feed has gone quiet).
  void setIdle(std::function<void()> on_idle, std::chrono::milliseconds every);
  /// Stops taking datagrams: pop() returns what is queued, then false.
  void close();
  /// Serves `p` from now on, sends its CAT063 and its event.
  void publish(Publication p);
  /// Stops the network thread and closes every socket.
  void stop();

  IntakeCounts intake() const;
  std::vector<std::uint16_t> udpPorts() const;
  std::uint16_t httpPort() const;
  /// CAT063 datagrams sent, and those the socket refused.
  std::int64_t cat063Sent() const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace radreg::service
