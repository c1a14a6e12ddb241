// The service's HTTP side (docs/service.md, "HTTP"): GET only, requests of bounded size read
// within a deadline, at most max_clients connections at once. Routes: the dashboard's files,
// /api/estimate, /api/health, /api/history, /metrics and the event stream /api/events.
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <fstream>
#include <sstream>

#include "detail/service_impl.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::service {

namespace beast = boost::beast;
namespace http = beast::http;

namespace {

constexpr auto kReadDeadline = std::chrono::seconds(30);
constexpr std::size_t kMaxRequestOctets = 8192;

// The dashboard's files, read once: only these names are served (no path from a request ever
// reaches the file system).
const std::array<std::pair<const char*, const char*>, 3> kWebFiles = {
    {{"index.html", "text/html; charset=utf-8"},
     {"dashboard.js", "text/javascript; charset=utf-8"},
     {"dashboard.css", "text/css; charset=utf-8"}}};

// The whole number of `key` in the target's query ("/api/history?after=12"), or -1.
std::int64_t queryNumber(const std::string& target, const std::string& key) {
  const std::size_t q = target.find('?');
  if (q == std::string::npos) return -1;
  const std::string query = "&" + target.substr(q + 1);
  const std::size_t at = query.find("&" + key + "=");
  if (at == std::string::npos) return -1;
  std::int64_t v = 0;
  for (std::size_t i = at + key.size() + 2; i < query.size() && query[i] != '&'; ++i) {
    if (query[i] < '0' || query[i] > '9' || v > 1'000'000'000'000) return -1;
    v = 10 * v + (query[i] - '0');
  }
  return v;
}

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(Service::Impl& s, tcp::socket socket) : s_(s), stream_(std::move(socket)) {}
  ~Session() {
    if (!handed_over_ && s_.open_connections > 0) --s_.open_connections;
  }
  void read() {
    parser_.emplace();
    parser_->header_limit(kMaxRequestOctets);
    parser_->body_limit(kMaxRequestOctets);
    stream_.expires_after(kReadDeadline);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (!ec) self->respond(self->parser_->release());
                     });
  }

 private:
  using Request = http::request<http::string_body>;
  using Response = http::response<http::string_body>;

  void respond(const Request& req) {
    ++s_.http_requests;
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return send(req, http::status::method_not_allowed, "text/plain", "GET only\n");
    std::string path(req.target());
    path = path.substr(0, path.find('?'));
    if (path == "/api/events") return startEvents(req);
    const std::shared_ptr<const Publication> p = s_.current;
    if (path == "/api/estimate") {
      if (!p) return send(req, http::status::service_unavailable, "text/plain", "starting\n");
      return send(req, http::status::ok, "application/json", p->estimate_json);
    }
    if (path == "/api/health") {
      if (!p)
        return send(req, http::status::service_unavailable, "application/json",
                    R"({"status":"starting"})");
      return send(req, p->healthy ? http::status::ok : http::status::service_unavailable,
                  "application/json", p->health_json);
    }
    if (path == "/api/history") {
      const std::int64_t after = queryNumber(std::string(req.target()), "after");
      std::string body = "[";
      for (const auto& [seq, entry] : s_.history)
        if (seq > after) (body += body.size() > 1 ? "," : "") += entry;
      return send(req, http::status::ok, "application/json", body + "]");
    }
    if (path == "/metrics")
      return send(req, http::status::ok, "text/plain; version=0.0.4",
                  (p ? p->metrics : std::string()) + s_.serviceMetrics());
    const std::string name = path == "/" ? "index.html" : path.substr(1);
    const auto f = s_.files.find(name);
    if (f != s_.files.end()) return send(req, http::status::ok, f->second.first, f->second.second);
    send(req, http::status::not_found, "text/plain", "no such page: " + path + "\n");
  }

  void send(const Request& req, http::status status, const std::string& type, std::string body) {
    auto res = std::make_shared<Response>(status, req.version());
    res->set(http::field::server, "radreg");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(req.keep_alive());
    res->body() = req.method() == http::verb::head ? std::string() : std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res,
                      [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
                        if (!ec && res->keep_alive()) self->read();
                      });
  }

  // The event stream: the response's header now, then every publication's entry as an event
  // (Service::Impl::broadcast); the connection stays open until the browser goes.
  void startEvents(const Request& req) {
    static const std::string kHeader =
        "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
        "Connection: close\r\n\r\n";
    (void)req;
    auto client = std::make_shared<EventClient>(stream_.release_socket());
    handed_over_ = true;  // the connection is counted open while the stream lives
    client->pending.push_back(std::make_shared<const std::string>(kHeader));
    if (!s_.history.empty())
      client->pending.push_back(std::make_shared<const std::string>(
          "event: estimate\ndata: " + s_.history.back().second + "\n\n"));
    s_.events.push_back(client);
    s_.writeEvents(client);
  }

  Service::Impl& s_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  bool handed_over_ = false;
};

}  // namespace

void openHttp(Service::Impl& s) {
  const Endpoint& e = s.options.http;
  boost::system::error_code ec;
  const tcp::endpoint at(asio::ip::make_address(e.address), e.port);
  s.acceptor.open(at.protocol(), ec);
  if (!ec) s.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(at, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw InputError("--http", e.toString() + ": cannot listen: " + ec.message());
  s.http_port = s.acceptor.local_endpoint().port();
  if (s.options.web_root.empty()) return;
  for (const auto& [name, type] : kWebFiles) {
    const std::string path = s.options.web_root + "/" + name;
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("--web", "'" + path + "': cannot read the dashboard's file " + name);
    std::ostringstream text;
    text << f.rdbuf();
    s.files[name] = {type, text.str()};
  }
}

void Service::Impl::accept() {
  acceptor.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) {
      if (open_connections >= options.max_clients) {
        // Refused at once, without reading: the connection's slot is what is bounded.
        ++http_refused;
        static const std::string kBusy =
            "HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
        boost::system::error_code ignored;
        asio::write(socket, asio::buffer(kBusy), ignored);
      } else {
        ++open_connections;
        std::make_shared<Session>(*this, std::move(socket))->read();
      }
    }
    accept();
  });
}

std::string Service::Impl::serviceMetrics() const {
  const IntakeCounts c = intake();
  std::ostringstream m;
  auto counter = [&](const char* name, const char* help, std::int64_t v,
                     const char* type = "counter") {
    m << "# HELP " << name << " " << help << "\n# TYPE " << name << " " << type << "\n"
      << name << " " << v << "\n";
  };
  counter("radreg_udp_datagrams_total", "Datagrams received on the --udp sockets.", c.datagrams);
  counter("radreg_udp_octets_total", "Octets of those datagrams.", c.octets);
  counter("radreg_udp_dropped_total",
          "Datagrams dropped because the registration fell --max-queued behind.",
          c.dropped_queue_full);
  counter("radreg_udp_receive_errors_total", "Receive errors on the --udp sockets.",
          c.receive_errors);
  counter("radreg_udp_queued", "Datagrams waiting for the registration now.", c.queued, "gauge");
  counter("radreg_cat063_datagrams_total", "CAT063 datagrams sent.", cat063_sent.load());
  counter("radreg_cat063_errors_total", "CAT063 datagrams the socket refused.",
          cat063_errors.load());
  counter("radreg_http_requests_total", "HTTP requests answered.", http_requests);
  counter("radreg_http_refused_total", "HTTP connections refused past --max-clients.",
          http_refused);
  counter("radreg_http_connections", "HTTP connections open now.",
          static_cast<std::int64_t>(open_connections), "gauge");
  counter("radreg_event_clients_dropped_total", "Event streams closed for falling behind.",
          events_dropped);
  counter("radreg_history_dropped_total", "Publications dropped from /api/history (--max-history).",
          history_dropped);
  m << "# HELP radreg_publication_age_seconds Seconds since the estimate was last published.\n"
       "# TYPE radreg_publication_age_seconds gauge\nradreg_publication_age_seconds ";
  if (current)
    m << std::chrono::duration<double>(std::chrono::steady_clock::now() - published_at).count();
  else
    m << "NaN";
  m << "\n";
  return m.str();
}

}  // namespace radreg::service
