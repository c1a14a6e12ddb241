// The service's sockets and state, shared by service.cpp (intake, publication, lifecycle) and
// http.cpp (the HTTP sessions). Everything but the datagram queue lives on the network thread:
// publish() posts to it, so the publication, the history and the event streams need no lock.
// Private to service/.
#pragma once

#include <boost/asio.hpp>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "radreg/service/service.hpp"

namespace radreg::service {

namespace asio = boost::asio;
using asio::ip::tcp;
using asio::ip::udp;

/// An open event stream: its socket and the events not yet written. A client that falls more
/// than kMaxPending events behind is closed (counted), so that a stalled browser holds no
/// memory.
struct EventClient {
  static constexpr std::size_t kMaxPending = 16;
  explicit EventClient(tcp::socket s) : socket(std::move(s)) {}
  tcp::socket socket;
  std::deque<std::shared_ptr<const std::string>> pending;
  bool writing = false;
};

class Service::Impl {
 public:
  explicit Impl(ServiceOptions options);

  ServiceOptions options;
  asio::io_context io;
  asio::signal_set signals{io};
  std::thread thread;

  // Intake: a socket and a receive buffer per --udp.
  struct Socket {
    explicit Socket(asio::io_context& io) : socket(io) {}
    udp::socket socket;
    udp::endpoint from;
    std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(65536);
  };
  std::vector<std::unique_ptr<Socket>> udp;
  void receive(Socket& s);

  // The queue the registration pops (the one thing two threads share).
  mutable std::mutex mutex;
  std::condition_variable ready;
  std::deque<pipeline::Datagram> queue;
  bool closed = false;
  IntakeCounts counts;
  IntakeCounts intake() const;    // the counts and the queue's length, under the lock
  std::function<void()> on_idle;  // called by pop() while it waits (the caller's thread)
  std::chrono::milliseconds idle_every{1000};

  // CAT063 out.
  std::optional<udp::socket> cat063;
  udp::endpoint cat063_to;
  std::atomic<std::int64_t> cat063_sent{0}, cat063_errors{0};

  // HTTP (http.cpp).
  tcp::acceptor acceptor{io};
  std::uint16_t http_port = 0;
  std::map<std::string, std::pair<std::string, std::string>> files;  // path: type, content
  void accept();
  std::string serviceMetrics() const;
  std::int64_t http_requests = 0, http_refused = 0, events_dropped = 0;
  std::size_t open_connections = 0;

  // The publication served, and the history of the dashboard's charts.
  std::shared_ptr<const Publication> current;
  std::chrono::steady_clock::time_point published_at;
  std::deque<std::pair<std::int64_t, std::string>> history;  // sequence, entry
  std::int64_t history_dropped = 0;
  std::list<std::shared_ptr<EventClient>> events;
  void onPublish(std::shared_ptr<const Publication> p);
  void broadcast(std::shared_ptr<const std::string> event);
  void writeEvents(const std::shared_ptr<EventClient>& c);
};

/// Opens the HTTP acceptor and loads the dashboard's files (http.cpp).
void openHttp(Service::Impl& s);

}  // namespace radreg::service
