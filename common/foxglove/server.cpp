#include "common/foxglove/server.hpp"

#include <array>
#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <chrono>
#include <cstdio>
#include <deque>
#include <limits>
#include <list>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/foxglove/access.hpp"

namespace taut::foxglove {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace ssl = net::ssl;
using tcp = net::ip::tcp;
using error_code = beast::error_code;
using Clock = std::chrono::steady_clock;
using Plain = beast::tcp_stream;
using Tls = beast::ssl_stream<beast::tcp_stream>;

namespace {

// Control texts a client may have waiting (answers to its own requests: a client that floods
// requests without reading loses the answers, not the server).
constexpr std::size_t kMaxTexts = 64;
// Publications posted to the I/O thread and not yet handed out; beyond it they are dropped.
constexpr std::uint64_t kMaxPosted = 4096;
// The largest request header read (a browser's is under 2 kB).
constexpr std::uint32_t kMaxHeader = 8 * 1024;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

// A WebSocket client, as Server::Impl holds it whatever its stream.
class WsClient {
 public:
  virtual ~WsClient() = default;
  virtual void offer(std::uint32_t channel, std::uint64_t ns,
                     const std::shared_ptr<const std::string>& payload) = 0;
  // Sends what waits, then closes with 1001 and `reason`.
  virtual void finish(const std::string& reason) = 0;
  // Closed, or closing: no longer one of the clients served (max_clients).
  virtual bool done() const = 0;
};

// An HTTP connection being read, as Server::Impl holds it to crowd out the oldest.
class HttpClient {
 public:
  virtual ~HttpClient() = default;
  virtual void drop() = 0;
};

struct Server::Impl {
  ServerOptions options;
  std::vector<Channel> channels;
  std::set<std::uint32_t> channel_ids;
  std::string advertisement;
  std::string session_id;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::optional<ssl::context> tls;
  std::vector<std::weak_ptr<WsClient>> sessions;  // I/O thread only
  std::list<std::weak_ptr<HttpClient>> http;      // I/O thread only, oldest first
  // The newest message of each channel, for a new subscription (I/O thread only).
  std::map<std::uint32_t, std::pair<std::uint64_t, std::shared_ptr<const std::string>>> latest;
  std::atomic<std::uint64_t> clients{0}, clients_total{0}, clients_refused{0}, timed_out{0},
      sent{0}, dropped{0}, bytes{0}, bad_requests{0}, http_requests{0}, http_dropped{0},
      unauthorized{0}, posted{0};
  std::uint16_t port = 0;
  net::steady_timer accept_delay{ioc};
  std::thread thread;

  void accept();
  void admit(tcp::socket socket);
  void offer(std::uint32_t channel, std::uint64_t ns,
             const std::shared_ptr<const std::string>& payload);
  bool stopping = false;  // shutdown() began: no new clients (I/O thread only)
  std::size_t live_sessions() {
    std::erase_if(sessions, [](const std::weak_ptr<WsClient>& w) {
      const auto s = w.lock();
      return !s || s->done();
    });
    return sessions.size();
  }
};

namespace {

template <class Stream>
class WsSession : public WsClient, public std::enable_shared_from_this<WsSession<Stream>> {
 public:
  WsSession(Stream&& stream, Server::Impl& s)
      : ws_(std::move(stream)), s_(s), watchdog_(ws_.get_executor()) {}

  // Accepts the upgrade `req`; `full`: only to say "server full" and close.
  void run(http::request<http::empty_body> req, bool full) {
    full_ = full;
    beast::get_lowest_layer(ws_).expires_never();  // the WebSocket's own timeouts from here
    const auto timeout = seconds(s_.options.client_timeout_s);
    websocket::stream_base::timeout t{};
    t.handshake_timeout = timeout;
    t.idle_timeout = timeout;  // a ping after half of it; closed when nothing came back
    t.keep_alive_pings = true;
    ws_.set_option(t);
    ws_.set_option(websocket::stream_base::decorator([name = s_.options.name](auto& res) {
      res.set(http::field::sec_websocket_protocol, std::string(kSubprotocol));
      res.set(http::field::server, name);
    }));
    ws_.read_message_max(64 * 1024);  // a client's requests are small
    ws_.async_accept(req,
                     [self = this->shared_from_this()](error_code ec) { self->on_accept(ec); });
  }

  void finish(const std::string& reason) override {
    say_goodbye(websocket::close_code::going_away, reason);
  }
  bool done() const override { return done_; }

  // A new message of `channel` for its subscription: the newest replaces one waiting.
  void offer(std::uint32_t channel, std::uint64_t ns,
             const std::shared_ptr<const std::string>& payload) override {
    if (!open_) return;
    const auto by = by_channel_.find(channel);
    if (by == by_channel_.end()) return;
    Slot& slot = subs_.at(by->second);
    if (slot.payload) {
      ++s_.dropped;
    } else {
      ready_.push_back(by->second);
    }
    slot.payload = payload;
    slot.ns = ns;
    write();
  }

 private:
  struct Slot {
    std::uint32_t channel = 0;
    std::shared_ptr<const std::string> payload;  // waiting to be sent; null: nothing waits
    std::uint64_t ns = 0;
  };

  void on_accept(error_code ec) {
    if (ec) return;
    if (full_) {
      done_ = true;
      ++s_.clients_refused;
      const std::string why = "server full: at most " + std::to_string(s_.options.max_clients) +
                              " clients (taut bridge --max-clients)";
      out_text_ = status(StatusLevel::kError, why);
      ws_.text(true);
      ws_.async_write(net::buffer(out_text_), [self = this->shared_from_this(), why](error_code e,
                                                                                     std::size_t) {
        if (e) return;
        self->ws_.async_close({websocket::close_code::try_again_later, why}, [self](error_code) {});
      });
      return;
    }
    open_ = true;
    budget_ = s_.options.max_client_rate;  // a second's worth to start with
    ++s_.clients;
    ++s_.clients_total;
    idle_since_ = Clock::now();
    texts_.push_back(server_info(s_.options.name, s_.session_id));
    texts_.push_back(s_.advertisement);
    write();
    read();
    watch();
  }

  // Once a second: a client whose message has been stuck in its socket, or that has
  // subscribed to nothing, for client_timeout_s is closed. (A client that answers no ping is
  // closed by the WebSocket's own idle timeout.)
  void watch() {
    watchdog_.expires_after(std::chrono::seconds(1));
    watchdog_.async_wait([self = this->shared_from_this()](error_code ec) {
      if (ec || !self->open_ || !self->closing_.empty()) return;  // a close is under way
      const auto limit = seconds(self->s_.options.client_timeout_s);
      const auto now = Clock::now();
      if (self->writing_ && now - self->write_started_ > limit) {
        ++self->s_.timed_out;
        self->close();
        error_code ignored;
        beast::get_lowest_layer(self->ws_).socket().close(ignored);
        return;
      }
      if (self->subs_.empty() && now - self->idle_since_ > limit) {
        ++self->s_.timed_out;
        self->say_goodbye(websocket::close_code::policy_error, "no subscription");
        return;
      }
      self->watch();
    });
  }

  void read() {
    ws_.async_read(
        in_, [self = this->shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(error_code ec) {
    if (ec) {
      if (ec == beast::error::timeout && open_) ++s_.timed_out;
      return close();
    }
    if (!ws_.got_text()) {
      refuse("binary client messages are not offered (this bridge takes no publications)");
    } else {
      handle(parse_client_request(beast::buffers_to_string(in_.data())));
    }
    in_.consume(in_.size());
    read();
  }

  void subscribe(std::uint32_t id, std::uint32_t channel) {
    if (subs_.count(id)) {
      return refuse("subscribe: subscription id " + std::to_string(id) + " is in use");
    }
    if (!s_.channel_ids.count(channel)) {
      return refuse("subscribe: no channel " + std::to_string(channel) + " is advertised");
    }
    if (const auto by = by_channel_.find(channel); by != by_channel_.end()) {
      return refuse("subscribe: channel " + std::to_string(channel) +
                    " is subscribed already, as " + std::to_string(by->second) +
                    " (one subscription per channel)");
    }
    // A new subscription starts with the channel's newest message: a layer that changes
    // rarely (the map, the goal) is there at once, not at its next change.
    Slot& slot = subs_[id] = Slot{channel, nullptr, 0};
    by_channel_[channel] = id;
    if (const auto it = s_.latest.find(channel); it != s_.latest.end()) {
      slot.ns = it->second.first;
      slot.payload = it->second.second;
      ready_.push_back(id);
    }
  }

  void handle(const ClientRequest& r) {
    using Kind = ClientRequest::Kind;
    if (r.kind == Kind::kInvalid) return refuse(r.why);
    if (r.kind == Kind::kSubscribe) {
      for (const auto& [id, channel] : r.subscriptions) subscribe(id, channel);
      write();
      return;
    }
    for (std::uint32_t id : r.unsubscriptions) {
      const auto it = subs_.find(id);
      if (it == subs_.end()) {
        refuse("unsubscribe: no subscription " + std::to_string(id));
        continue;
      }
      by_channel_.erase(it->second.channel);
      subs_.erase(it);
      std::erase(ready_, id);  // ready_ holds only live subscriptions: one per channel at most
    }
    if (subs_.empty()) idle_since_ = Clock::now();
  }

  void refuse(const std::string& why) {
    ++s_.bad_requests;
    if (texts_.size() < kMaxTexts) texts_.push_back(status(StatusLevel::kError, why));
    write();
  }

  // Whether a message of `size` bytes may go now under max_client_rate (a token bucket of one
  // second's bytes); if not, write() is called again when it may.
  bool within_rate(std::size_t size) {
    const double rate = s_.options.max_client_rate;
    if (rate <= 0) return true;
    const auto now = Clock::now();
    budget_ =
        std::min(rate, budget_ + rate * std::chrono::duration<double>(now - refilled_).count());
    refilled_ = now;
    if (budget_ > 0) {
      budget_ -= static_cast<double>(size);  // may go below 0: the next waits for it
      return true;
    }
    if (!throttled_) {
      throttled_ = true;
      watchdog_rate_.expires_after(seconds(-budget_ / rate));
      watchdog_rate_.async_wait([self = this->shared_from_this()](error_code ec) {
        self->throttled_ = false;
        if (!ec) self->write();
      });
    }
    return false;
  }

  void write() {
    if (writing_ || !open_) return;
    if (!texts_.empty()) {
      out_text_ = std::move(texts_.front());
      texts_.pop_front();
      start_write();
      ws_.text(true);
      ws_.async_write(net::buffer(out_text_),
                      [self = this->shared_from_this()](error_code ec, std::size_t) {
                        self->on_write(ec, false);
                      });
      return;
    }
    while (!ready_.empty()) {
      const std::uint32_t id = ready_.front();
      const auto it = subs_.find(id);
      if (it == subs_.end() || !it->second.payload) {  // unsubscribed since
        ready_.pop_front();
        continue;
      }
      if (throttled_ || !within_rate(it->second.payload->size())) return;
      ready_.pop_front();
      out_payload_ = std::move(it->second.payload);
      it->second.payload.reset();
      header_ = message_data_header(id, it->second.ns);
      start_write();
      ws_.binary(true);
      const std::array<net::const_buffer, 2> frame{net::buffer(header_),
                                                   net::buffer(*out_payload_)};
      ws_.async_write(frame, [self = this->shared_from_this()](error_code ec, std::size_t) {
        self->on_write(ec, true);
      });
      return;
    }
    if (!closing_.empty() && !throttled_) {  // nothing waits: say goodbye
      start_write();
      ws_.async_close({close_code_, closing_}, [self = this->shared_from_this()](error_code) {
        self->writing_ = false;
        self->close();
      });
    }
  }

  // Closes with `code` and `reason` once what waits is sent (or at once for an idle client);
  // the client stops counting as served now.
  void say_goodbye(websocket::close_code code, std::string reason) {
    if (!closing_.empty()) return;
    if (reason.empty()) reason = "closing";
    if (reason.size() > 120) reason.resize(120);  // a close frame's reason holds 123 bytes
    close_code_ = code;
    closing_ = std::move(reason);
    done_ = true;
    write();
  }

  void start_write() {
    writing_ = true;
    write_started_ = Clock::now();
  }

  void on_write(error_code ec, bool data) {
    writing_ = false;
    if (ec) return close();
    if (data) {
      ++s_.sent;
      s_.bytes += out_payload_->size();
      out_payload_.reset();
    }
    write();
  }

  void close() {
    if (open_) --s_.clients;
    open_ = false;
    done_ = true;
    subs_.clear();
    by_channel_.clear();
    ready_.clear();
    texts_.clear();
    error_code ignored;
    watchdog_.cancel(ignored);
    watchdog_rate_.cancel(ignored);
  }

  websocket::stream<Stream> ws_;
  Server::Impl& s_;
  std::string closing_;  // say_goodbye()'s reason: close once nothing waits
  websocket::close_code close_code_ = websocket::close_code::going_away;
  bool done_ = false;
  net::steady_timer watchdog_, watchdog_rate_{ws_.get_executor()};
  beast::flat_buffer in_;
  std::map<std::uint32_t, Slot> subs_;                 // subscription id -> its slot
  std::map<std::uint32_t, std::uint32_t> by_channel_;  // channel -> its subscription id
  std::deque<std::uint32_t> ready_;  // subscriptions with a payload waiting, oldest first
  std::deque<std::string> texts_;
  bool open_ = false, writing_ = false, throttled_ = false, full_ = false;
  Clock::time_point write_started_, idle_since_, refilled_ = Clock::now();
  double budget_ = 0;
  std::string out_text_;
  std::array<std::uint8_t, 13> header_{};
  std::shared_ptr<const std::string> out_payload_;
};

template <class Stream>
class HttpSession : public HttpClient, public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, Server::Impl& s) : stream_(std::move(stream)), s_(s) {
    parser_.header_limit(kMaxHeader);
    // A body is never read: a request announcing one is answered from its header at once.
    // (Not boost::none: Boost 1.74's parser compares a Content-Length with it as "greater".)
    parser_.body_limit(std::numeric_limits<std::uint64_t>::max());
  }

  void run() {
    beast::get_lowest_layer(stream_).expires_after(seconds(s_.options.http_timeout_s));
    if constexpr (std::is_same_v<Stream, Tls>) {
      stream_.async_handshake(ssl::stream_base::server,
                              [self = this->shared_from_this()](error_code ec) {
                                if (ec) return self->lost();
                                self->read();
                              });
    } else {
      read();
    }
  }

  void drop() override {
    if (!reading_) return;  // its header came: it is being answered
    error_code ignored;
    beast::get_lowest_layer(stream_).socket().close(ignored);
  }

 private:
  // The header only: a body is never read (nothing here takes one).
  void read() {
    http::async_read_header(stream_, buffer_, parser_,
                            [self = this->shared_from_this()](error_code ec, std::size_t) {
                              if (ec) return self->lost();
                              self->reading_ = false;
                              self->on_header();
                            });
  }

  // Closed before a whole header came: too slow, crowded out, too long, or not HTTP (or TLS).
  void lost() { ++s_.http_dropped; }

  void on_header() {
    const auto& req = parser_.get();
    auto field = [&](http::field f) {
      const auto v = req[f];
      return std::string_view(v.data(), v.size());
    };
    const auto target = std::string_view(req.target().data(), req.target().size());
    const bool authorized = token_presented(target, field(http::field::cookie),
                                            field(http::field::authorization), s_.options.token);
    if (websocket::is_upgrade(req)) return upgrade(authorized);
    ++s_.http_requests;
    if (!authorized) {
      ++s_.unauthorized;
      return respond(http::status::unauthorized,
                     "this server needs its token: open the address it printed "
                     "(http://HOST:PORT/?token=...)\n");
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      return respond(http::status::method_not_allowed, "only GET is served\n");
    }
    std::string path(target.substr(0, target.find('?')));
    const auto it = s_.options.files.find(path);
    if (it == s_.options.files.end()) {
      return respond(http::status::not_found, "no such page: " + path + "\n");
    }
    // A page opened with ?token= keeps the token as a cookie for what it loads next.
    std::string cookie;
    if (!s_.options.token.empty())
      cookie = "taut_token=" + s_.options.token + "; Path=/; HttpOnly; SameSite=Strict" +
               (s_.tls ? "; Secure" : "");
    respond(http::status::ok, std::string(it->second.body), it->second.content_type, cookie);
  }

  void upgrade(bool authorized) {
    const auto& req = parser_.get();
    const auto origin = req[http::field::origin];
    const auto host = req[http::field::host];
    if (!host_allowed(std::string_view(host.data(), host.size()), s_.port)) {
      ++s_.clients_refused;
      return respond(http::status::forbidden,
                     "Host " + std::string(host) +
                         ": connect by this server's address or localhost and its port "
                         "(a DNS name may have been pointed here by another site)\n");
    }
    if (!origin_allowed(std::string_view(origin.data(), origin.size()),
                        std::string_view(host.data(), host.size()))) {
      ++s_.clients_refused;
      return respond(
          http::status::forbidden,
          "a page of another site (Origin " + std::string(origin) + ") may not read this server\n");
    }
    if (!authorized) {
      ++s_.unauthorized;
      return respond(http::status::unauthorized,
                     "this server needs its token: ws://HOST:PORT/?token=... (as printed)\n");
    }
    const auto offered = req[http::field::sec_websocket_protocol];
    if (!offers_subprotocol(std::string_view(offered.data(), offered.size()))) {
      ++s_.clients_refused;
      return respond(http::status::bad_request, "this server speaks the WebSocket subprotocol " +
                                                    std::string(kSubprotocol) + " only\n");
    }
    if (s_.stopping) {
      return respond(http::status::service_unavailable, "the server is stopping\n");
    }
    const bool full = s_.live_sessions() >= s_.options.max_clients;
    auto ws = std::make_shared<WsSession<Stream>>(std::move(stream_), s_);
    if (!full) s_.sessions.push_back(ws);
    ws->run(parser_.release(), full);
  }

  void respond(http::status status, std::string body,
               const std::string& type = "text/plain; charset=utf-8",
               const std::string& cookie = "") {
    const auto& req = parser_.get();
    res_ = {status, req.version()};
    res_.set(http::field::server, s_.options.name);
    res_.set(http::field::content_type, type);
    res_.set(http::field::cache_control, "no-store");
    if (!cookie.empty()) res_.set(http::field::set_cookie, cookie);
    res_.keep_alive(false);
    if (req.method() != http::verb::head) res_.body() = std::move(body);
    res_.prepare_payload();
    beast::get_lowest_layer(stream_).expires_after(seconds(s_.options.http_timeout_s));
    http::async_write(stream_, res_, [self = this->shared_from_this()](error_code, std::size_t) {
      if constexpr (std::is_same_v<Stream, Tls>) {
        self->stream_.async_shutdown([self](error_code) {});
      } else {
        error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      }
    });
  }

  Stream stream_;
  Server::Impl& s_;
  bool reading_ = true;
  beast::flat_buffer buffer_{kMaxHeader};
  http::request_parser<http::empty_body> parser_;
  http::response<http::string_body> res_;
};

}  // namespace

void Server::Impl::admit(tcp::socket socket) {
  std::erase_if(http, [](const std::weak_ptr<HttpClient>& w) { return w.expired(); });
  // At the cap the oldest connection still being read goes: a client that sends its request
  // at once is never the oldest for long, one that trickles it is.
  while (!http.empty() && http.size() >= std::max<std::size_t>(options.max_http, 1)) {
    if (auto oldest = http.front().lock()) oldest->drop();
    http.pop_front();
  }
  std::shared_ptr<HttpClient> session;
  if (tls) {
    auto s = std::make_shared<HttpSession<Tls>>(Tls(std::move(socket), *tls), *this);
    s->run();
    session = s;
  } else {
    auto s = std::make_shared<HttpSession<Plain>>(Plain(std::move(socket)), *this);
    s->run();
    session = s;
  }
  http.push_back(session);
}

void Server::Impl::accept() {
  acceptor.async_accept([this](error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (ec) {  // e.g. out of file descriptors: try again shortly, not in a busy loop
      accept_delay.expires_after(std::chrono::milliseconds(100));
      accept_delay.async_wait([this](error_code e) {
        if (!e) accept();
      });
      return;
    }
    admit(std::move(socket));
    accept();
  });
}

void Server::Impl::offer(std::uint32_t channel, std::uint64_t ns,
                         const std::shared_ptr<const std::string>& payload) {
  if (!channel_ids.count(channel)) return;
  latest[channel] = {ns, payload};
  for (const auto& w : sessions) {
    if (auto s = w.lock()) s->offer(channel, ns, payload);
  }
}

namespace {

ssl::context tls_context(const std::string& cert, const std::string& key) {
  ssl::context ctx(ssl::context::tls_server);
  ctx.set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                  ssl::context::no_sslv3 | ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1);
  error_code ec;
  ctx.use_certificate_chain_file(cert, ec);
  if (ec) throw std::runtime_error("TLS certificate '" + cert + "': " + ec.message());
  ctx.use_private_key_file(key, ssl::context::pem, ec);
  if (ec) throw std::runtime_error("TLS key '" + key + "': " + ec.message());
  return ctx;
}

}  // namespace

Server::Server(ServerOptions options, std::vector<Channel> channels)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.channels = std::move(channels);
  for (const Channel& c : m.channels) m.channel_ids.insert(c.id);
  m.advertisement = advertise(m.channels);
  m.session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch() /
                                std::chrono::milliseconds(1));
  if (m.options.tls_cert.empty() != m.options.tls_key.empty()) {
    throw std::runtime_error("TLS needs both a certificate and its key");
  }
  if (!m.options.tls_cert.empty())
    m.tls.emplace(tls_context(m.options.tls_cert, m.options.tls_key));
  const std::string where = m.options.bind + ":" + std::to_string(m.options.port);
  error_code ec;
  const auto address = net::ip::make_address(m.options.bind, ec);
  if (ec) throw std::runtime_error("'" + m.options.bind + "' is not an IP address");
  const tcp::endpoint endpoint(address, m.options.port);
  m.acceptor.open(endpoint.protocol(), ec);
  if (!ec) m.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) m.acceptor.bind(endpoint, ec);
  if (!ec) m.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  m.port = m.acceptor.local_endpoint().port();
  m.accept();
  m.thread = std::thread([&m] { m.ioc.run(); });
}

Server::~Server() {
  Impl& m = *impl_;
  net::post(m.ioc, [&m] {
    error_code ignored;
    m.acceptor.close(ignored);
  });
  m.ioc.stop();
  if (m.thread.joinable()) m.thread.join();
}

std::uint16_t Server::port() const { return impl_->port; }

void Server::publish(std::uint32_t channel, std::uint64_t receive_ns,
                     std::shared_ptr<const std::string> payload) {
  Impl& m = *impl_;
  if (m.posted.load() >= kMaxPosted) {
    ++m.dropped;
    return;
  }
  ++m.posted;
  net::post(m.ioc, [&m, channel, receive_ns, p = std::move(payload)] {
    --m.posted;
    m.offer(channel, receive_ns, p);
  });
}

void Server::shutdown(const std::string& reason, double timeout_s) {
  Impl& m = *impl_;
  net::post(m.ioc, [&m, reason] {
    m.stopping = true;
    error_code ignored;
    m.acceptor.close(ignored);
    for (const auto& w : m.sessions) {
      if (auto s = w.lock()) s->finish(reason);
    }
  });
  const auto deadline = Clock::now() + seconds(timeout_s);
  while (m.clients.load() > 0 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

ServerStats Server::stats() const {
  const Impl& m = *impl_;
  ServerStats s;
  s.clients = m.clients.load();
  s.clients_total = m.clients_total.load();
  s.clients_refused = m.clients_refused.load();
  s.clients_timed_out = m.timed_out.load();
  s.messages_sent = m.sent.load();
  s.messages_dropped = m.dropped.load();
  s.bytes_sent = m.bytes.load();
  s.bad_requests = m.bad_requests.load();
  s.http_requests = m.http_requests.load();
  s.http_dropped = m.http_dropped.load();
  s.unauthorized = m.unauthorized.load();
  return s;
}

}  // namespace taut::foxglove
