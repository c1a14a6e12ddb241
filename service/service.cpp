#include "radreg/service/service.hpp"

#include <csignal>
#include <sstream>

#include "detail/service_impl.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"

namespace radreg::service {

Endpoint parseEndpoint(const std::string& text, const std::string& field) {
  const std::size_t colon = text.rfind(':');
  auto bad = [&](const std::string& why) {
    return InputError(
        field, "expected ADDR:PORT (e.g. 239.1.1.1:8600, [::1]:8063), got '" + text + "': " + why);
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw bad("no address or no port");
  std::string address = text.substr(0, colon);
  if (address.size() >= 2 && address.front() == '[' && address.back() == ']')
    address = address.substr(1, address.size() - 2);
  const std::string port_text = text.substr(colon + 1);
  if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos)
    throw bad("the port is not a number");
  const unsigned long port = std::stoul(port_text);
  if (port > 65535) throw bad("the port is past 65535");
  boost::system::error_code ec;
  asio::ip::make_address(address, ec);
  if (ec) throw bad("'" + address + "' is not an IPv4 or IPv6 address");
  return {address, static_cast<std::uint16_t>(port)};
}

bool Endpoint::multicast() const { return asio::ip::make_address(address).is_multicast(); }

std::string Endpoint::toString() const {
  const bool v6 = address.find(':') != std::string::npos;
  return (v6 ? "[" + address + "]" : address) + ":" + std::to_string(port);
}

void ServiceOptions::validate() const {
  if (udp.empty()) throw InputError("--udp", "give at least one ADDR:PORT to take ASTERIX from");
  for (const Endpoint& e : udp) parseEndpoint(e.toString(), "--udp");
  parseEndpoint(http.toString(), "--http");
  if (cat063) parseEndpoint(cat063->toString(), "--cat063");
  if (max_queued < 1) throw InputError("--max-queued", "must be at least 1, got 0");
  if (max_history < 1) throw InputError("--max-history", "must be at least 1, got 0");
  if (max_clients < 1) throw InputError("--max-clients", "must be at least 1, got 0");
}

namespace {

// A socket of the intake: unicast bound to its address; multicast bound to the port on every
// interface, joined to the group.
void openIntake(udp::socket& s, const Endpoint& e) {
  const asio::ip::address a = asio::ip::make_address(e.address);
  boost::system::error_code ec;
  s.open(a.is_v4() ? udp::v4() : udp::v6(), ec);
  if (!ec && a.is_multicast()) s.set_option(asio::socket_base::reuse_address(true), ec);
  // A deep kernel buffer: a burst waits there while the registration catches up. The kernel
  // caps it at net.core.rmem_max.
  if (!ec) s.set_option(asio::socket_base::receive_buffer_size(8 << 20), ec);
  if (!ec) {
    const asio::ip::address bind_to =
        a.is_multicast() ? (a.is_v4() ? asio::ip::address(asio::ip::address_v4::any())
                                      : asio::ip::address(asio::ip::address_v6::any()))
                         : a;
    s.bind(udp::endpoint(bind_to, e.port), ec);
  }
  if (!ec && a.is_multicast()) s.set_option(asio::ip::multicast::join_group(a), ec);
  if (ec) throw InputError("--udp", e.toString() + ": cannot open the socket: " + ec.message());
}

}  // namespace

Service::Impl::Impl(ServiceOptions o) : options(std::move(o)) {
  options.validate();
  for (const Endpoint& e : options.udp) {
    udp.push_back(std::make_unique<Socket>(io));
    openIntake(udp.back()->socket, e);
  }
  if (options.cat063) {
    const asio::ip::address a = asio::ip::make_address(options.cat063->address);
    cat063.emplace(io);
    boost::system::error_code ec;
    cat063->open(a.is_v4() ? udp::v4() : udp::v6(), ec);
    if (ec)
      throw InputError("--cat063",
                       options.cat063->toString() + ": cannot open the socket: " + ec.message());
    cat063_to = udp::endpoint(a, options.cat063->port);
  }
  openHttp(*this);
}

void Service::Impl::receive(Socket& s) {
  s.socket.async_receive_from(
      asio::buffer(s.buffer), s.from, [this, &s](boost::system::error_code ec, std::size_t n) {
        if (ec == asio::error::operation_aborted) return;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (closed) return;
          if (ec) {
            ++counts.receive_errors;
          } else {
            ++counts.datagrams;
            counts.octets += static_cast<std::int64_t>(n);
            if (queue.size() >= options.max_queued) {
              ++counts.dropped_queue_full;
            } else {
              const double now =
                  std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                      .count();
              queue.push_back(
                  {now, std::vector<std::uint8_t>(
                            s.buffer.begin(), s.buffer.begin() + static_cast<std::ptrdiff_t>(n))});
              ready.notify_one();
            }
          }
        }
        receive(s);
      });
}

void Service::Impl::onPublish(std::shared_ptr<const Publication> p) {
  current = p;
  published_at = std::chrono::steady_clock::now();
  if (!p->history_entry.empty()) {
    history.emplace_back(p->sequence, p->history_entry);
    while (history.size() > options.max_history) {
      history.pop_front();
      ++history_dropped;
    }
    broadcast(
        std::make_shared<const std::string>("event: estimate\ndata: " + p->history_entry + "\n\n"));
  }
  if (cat063 && !p->cat063.empty()) {
    // One datagram per data block (the blocks are the encoder's own: well formed).
    for (const std::span<const std::uint8_t> block :
         pipeline::asterix::dataBlocks(p->cat063, "cat063")) {
      boost::system::error_code ec;
      cat063->send_to(asio::buffer(block.data(), block.size()), cat063_to, 0, ec);
      ++(ec ? cat063_errors : cat063_sent);
    }
  }
}

void Service::Impl::broadcast(std::shared_ptr<const std::string> event) {
  for (auto it = events.begin(); it != events.end();) {
    const std::shared_ptr<EventClient>& c = *it;
    if (c->pending.size() >= EventClient::kMaxPending) {
      ++events_dropped;
      if (open_connections > 0) --open_connections;
      boost::system::error_code ignored;
      c->socket.close(ignored);
      it = events.erase(it);
      continue;
    }
    c->pending.push_back(event);
    writeEvents(c);
    ++it;
  }
}

void Service::Impl::writeEvents(const std::shared_ptr<EventClient>& c) {
  if (c->writing || c->pending.empty()) return;
  c->writing = true;
  const std::shared_ptr<const std::string> next = c->pending.front();
  asio::async_write(c->socket, asio::buffer(*next),
                    [this, c, next](boost::system::error_code ec, std::size_t) {
                      c->writing = false;
                      if (ec) {  // the browser went away
                        events.remove(c);
                        if (open_connections > 0) --open_connections;
                        return;
                      }
                      c->pending.pop_front();
                      writeEvents(c);
                    });
}

Service::Service(ServiceOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Service::~Service() { stop(); }

void Service::start(std::function<void(int)> on_signal) {
  Impl& s = *impl_;
  s.signals.add(SIGINT);
  s.signals.add(SIGTERM);
  s.signals.async_wait([this, on_signal](boost::system::error_code ec, int sig) {
    if (ec) return;
    if (on_signal) on_signal(sig);
    close();
  });
  for (auto& u : s.udp) s.receive(*u);
  s.accept();
  s.thread = std::thread([&s] { s.io.run(); });
}

bool Service::pop(pipeline::Datagram& datagram) {
  Impl& s = *impl_;
  std::unique_lock<std::mutex> lock(s.mutex);
  const auto ready = [&] { return !s.queue.empty() || s.closed; };
  while (!s.ready.wait_for(lock, s.idle_every, ready)) {
    if (!s.on_idle) continue;
    lock.unlock();  // the callback takes its time without holding the intake
    s.on_idle();
    lock.lock();
  }
  if (s.queue.empty()) return false;
  datagram = std::move(s.queue.front());
  s.queue.pop_front();
  return true;
}

void Service::setIdle(std::function<void()> on_idle, std::chrono::milliseconds every) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->on_idle = std::move(on_idle);
  impl_->idle_every = every;
}

void Service::close() {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mutex);
  s.closed = true;
  s.ready.notify_all();
}

void Service::publish(Publication p) {
  auto shared = std::make_shared<const Publication>(std::move(p));
  asio::post(impl_->io, [this, shared] { impl_->onPublish(shared); });
}

void Service::stop() {
  if (!impl_) return;
  close();
  Impl& s = *impl_;
  if (!s.thread.joinable()) return;
  // After what was posted before (the last publication and its CAT063): the sockets closed,
  // then the loop stopped.
  asio::post(s.io, [&s] {
    boost::system::error_code ignored;
    for (auto& u : s.udp) u->socket.close(ignored);
    s.acceptor.close(ignored);
    for (auto& c : s.events) c->socket.close(ignored);
    s.signals.cancel(ignored);
    s.io.stop();
  });
  s.thread.join();
}

IntakeCounts Service::Impl::intake() const {
  std::lock_guard<std::mutex> lock(mutex);
  IntakeCounts c = counts;
  c.queued = static_cast<std::int64_t>(queue.size());
  return c;
}

IntakeCounts Service::intake() const { return impl_->intake(); }

std::vector<std::uint16_t> Service::udpPorts() const {
  std::vector<std::uint16_t> ports;
  for (const auto& u : impl_->udp) ports.push_back(u->socket.local_endpoint().port());
  return ports;
}

std::uint16_t Service::httpPort() const { return impl_->http_port; }

std::int64_t Service::cat063Sent() const { return impl_->cat063_sent.load(); }

}  // namespace radreg::service
