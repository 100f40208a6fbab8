#include "common/foxglove/server.hpp"

#include <array>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdio>
#include <deque>
#include <set>
#include <stdexcept>
#include <thread>

namespace taut::foxglove {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using error_code = beast::error_code;

namespace {

// Subscriptions one client may hold; control texts it may have waiting (answers to its own
// requests: a client that floods requests without reading loses the answers, not the server).
constexpr std::size_t kMaxSubscriptions = 256;
constexpr std::size_t kMaxTexts = 64;
// Publications posted to the I/O thread and not yet handed out; beyond it they are dropped.
constexpr std::uint64_t kMaxPosted = 4096;
// HTTP connections being read or answered at once (each holds at most a small request);
// beyond it a new connection is closed at once.
constexpr std::size_t kMaxHttpSessions = 64;

bool offers_subprotocol(std::string_view header) {
  std::size_t pos = 0;
  while (pos <= header.size()) {
    std::size_t end = header.find(',', pos);
    if (end == std::string_view::npos) end = header.size();
    std::string_view token = header.substr(pos, end - pos);
    while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
    while (!token.empty() && token.back() == ' ') token.remove_suffix(1);
    if (token == kSubprotocol) return true;
    pos = end + 1;
  }
  return false;
}

// Whether the Host header names this server by an address, not by a DNS name: a page of
// another site can point its own name at this machine (DNS rebinding) and then be "same
// origin" with it, but it cannot make the browser send an IP literal or localhost as its Host.
// An IP literal (IPv4, or IPv6 in brackets) or localhost, with this server's port or none.
bool host_allowed(std::string_view host, std::uint16_t port) {
  std::string_view name = host;
  std::string_view port_text;
  if (name.starts_with('[')) {  // [v6]:port
    const auto close = name.find(']');
    if (close == std::string_view::npos) return false;
    port_text = name.substr(close + 1);
    name = name.substr(1, close - 1);
    if (!port_text.empty() && !port_text.starts_with(':')) return false;
    if (!port_text.empty()) port_text.remove_prefix(1);
  } else if (const auto colon = name.rfind(':'); colon != std::string_view::npos) {
    port_text = name.substr(colon + 1);
    name = name.substr(0, colon);
  }
  if (!port_text.empty() && port_text != std::to_string(port)) return false;
  if (name == "localhost") return true;
  boost::system::error_code ec;
  boost::asio::ip::make_address(std::string(name), ec);
  return !ec && !name.empty();
}

// Whether a browser page at `origin` may open the WebSocket: none given (Foxglove's desktop
// app, Node, tools), this server's own page (the same host and port as the Host header,
// which host_allowed() has checked), or Foxglove's web app over https. Any other site's page in
// the operator's browser is refused, so it cannot read the mission; so are a sandboxed or
// opaque origin ("null") and local files ("file://"), which any page can produce.
bool origin_allowed(std::string_view origin, std::string_view host) {
  if (origin.empty()) return true;
  std::string_view rest = origin;
  const bool https = rest.starts_with("https://");
  if (rest.starts_with("http://")) {
    rest.remove_prefix(7);
  } else if (https) {
    rest.remove_prefix(8);
  } else {
    return false;  // "null", file://, and anything that is no web origin
  }
  if (const auto slash = rest.find('/'); slash != std::string_view::npos)
    rest = rest.substr(0, slash);
  if (rest == host) return true;
  const std::string_view site = rest.substr(0, rest.find(':'));
  return https && (site == "foxglove.dev" || site.ends_with(".foxglove.dev"));
}

}  // namespace

class WsSession;

struct Server::Impl {
  ServerOptions options;
  std::vector<Channel> channels;
  std::set<std::uint32_t> channel_ids;
  std::string advertisement;
  std::string session_id;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::vector<std::weak_ptr<WsSession>> sessions;  // I/O thread only
  // The newest message of each channel, for a new subscription (I/O thread only).
  std::map<std::uint32_t, std::pair<std::uint64_t, std::shared_ptr<const std::string>>> latest;
  std::atomic<std::uint64_t> clients{0}, clients_total{0}, clients_refused{0}, sent{0}, dropped{0},
      bytes{0}, bad_requests{0}, http_requests{0}, posted{0};
  std::size_t http_sessions = 0;  // I/O thread only
  std::uint16_t port = 0;
  net::steady_timer accept_delay{ioc};
  std::thread thread;

  void accept();
  void offer(std::uint32_t channel, std::uint64_t ns,
             const std::shared_ptr<const std::string>& payload);
  std::size_t live_sessions() {
    std::erase_if(sessions, [](const std::weak_ptr<WsSession>& w) { return w.expired(); });
    return sessions.size();
  }
};

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, Server::Impl& s) : ws_(std::move(socket)), s_(s) {}

  void run(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([name = s_.options.name](auto& res) {
      res.set(http::field::sec_websocket_protocol, std::string(kSubprotocol));
      res.set(http::field::server, name);
    }));
    ws_.read_message_max(64 * 1024);  // a client's requests are small
    ws_.async_accept(req, [self = shared_from_this()](error_code ec) { self->on_accept(ec); });
  }

  // A new message of `channel` for every subscription to it: the newest replaces one waiting.
  void offer(std::uint32_t channel, std::uint64_t ns,
             const std::shared_ptr<const std::string>& payload) {
    if (!open_) return;
    for (auto& [id, slot] : subs_) {
      if (slot.channel != channel) continue;
      if (slot.payload) {
        ++s_.dropped;
      } else {
        ready_.push_back(id);
      }
      slot.payload = payload;
      slot.ns = ns;
    }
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
    open_ = true;
    ++s_.clients;
    ++s_.clients_total;
    texts_.push_back(server_info(s_.options.name, s_.session_id));
    texts_.push_back(s_.advertisement);
    write();
    read();
  }

  void read() {
    ws_.async_read(in_,
                   [self = shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(error_code ec) {
    if (ec) return close();
    if (!ws_.got_text()) {
      refuse("binary client messages are not offered (this bridge takes no publications)");
    } else {
      handle(parse_client_request(beast::buffers_to_string(in_.data())));
    }
    in_.consume(in_.size());
    read();
  }

  void handle(const ClientRequest& r) {
    using Kind = ClientRequest::Kind;
    if (r.kind == Kind::kInvalid) return refuse(r.why);
    if (r.kind == Kind::kSubscribe) {
      for (const auto& [id, channel] : r.subscriptions) {
        if (subs_.count(id)) {
          refuse("subscribe: subscription id " + std::to_string(id) + " is in use");
        } else if (!s_.channel_ids.count(channel)) {
          refuse("subscribe: no channel " + std::to_string(channel) + " is advertised");
        } else if (subs_.size() >= kMaxSubscriptions) {
          refuse("subscribe: at most " + std::to_string(kMaxSubscriptions) +
                 " subscriptions per client");
        } else {
          // A new subscription starts with the channel's newest message: a layer that
          // changes rarely (the map, the goal) is there at once, not at its next change.
          Slot& slot = subs_[id] = Slot{channel, nullptr, 0};
          if (const auto it = s_.latest.find(channel); it != s_.latest.end()) {
            slot.ns = it->second.first;
            slot.payload = it->second.second;
            ready_.push_back(id);
          }
        }
      }
      write();
      return;
    }
    for (std::uint32_t id : r.unsubscriptions) {
      if (!subs_.erase(id)) refuse("unsubscribe: no subscription " + std::to_string(id));
      std::erase(ready_, id);  // ready_ holds only live subscriptions: bounded by kMaxSubscriptions
    }
  }

  void refuse(const std::string& why) {
    ++s_.bad_requests;
    if (texts_.size() < kMaxTexts) texts_.push_back(status(StatusLevel::kError, why));
    write();
  }

  void write() {
    if (writing_ || !open_) return;
    if (!texts_.empty()) {
      out_text_ = std::move(texts_.front());
      texts_.pop_front();
      writing_ = true;
      ws_.text(true);
      ws_.async_write(
          net::buffer(out_text_),
          [self = shared_from_this()](error_code ec, std::size_t) { self->on_write(ec, false); });
      return;
    }
    while (!ready_.empty()) {
      const std::uint32_t id = ready_.front();
      ready_.pop_front();
      const auto it = subs_.find(id);
      if (it == subs_.end() || !it->second.payload) continue;  // unsubscribed since
      out_payload_ = std::move(it->second.payload);
      it->second.payload.reset();
      header_ = message_data_header(id, it->second.ns);
      writing_ = true;
      ws_.binary(true);
      const std::array<net::const_buffer, 2> frame{net::buffer(header_),
                                                   net::buffer(*out_payload_)};
      ws_.async_write(frame, [self = shared_from_this()](error_code ec, std::size_t) {
        self->on_write(ec, true);
      });
      return;
    }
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
    subs_.clear();
    ready_.clear();
    texts_.clear();
  }

  websocket::stream<beast::tcp_stream> ws_;
  Server::Impl& s_;
  beast::flat_buffer in_;
  std::map<std::uint32_t, Slot> subs_;  // subscription id -> its slot
  std::deque<std::uint32_t> ready_;     // subscriptions with a payload waiting, oldest first
  std::deque<std::string> texts_;
  bool open_ = false, writing_ = false;
  std::string out_text_;
  std::array<std::uint8_t, 13> header_{};
  std::shared_ptr<const std::string> out_payload_;
};

namespace {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Server::Impl& s) : stream_(std::move(socket)), s_(s) {}

  void run() {
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(
        stream_, buffer_, req_,
        [self = shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(error_code ec) {
    if (ec) return;
    if (websocket::is_upgrade(req_)) {
      const auto origin = req_[http::field::origin];
      const auto host = req_[http::field::host];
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
        return respond(http::status::forbidden, "a page of another site (Origin " +
                                                    std::string(origin) +
                                                    ") may not read this server\n");
      }
      const auto offered = req_[http::field::sec_websocket_protocol];
      if (!offers_subprotocol(std::string_view(offered.data(), offered.size()))) {
        ++s_.clients_refused;
        return respond(http::status::bad_request, "this server speaks the WebSocket subprotocol " +
                                                      std::string(kSubprotocol) + " only\n");
      }
      if (s_.live_sessions() >= s_.options.max_clients) {
        ++s_.clients_refused;
        return respond(http::status::service_unavailable,
                       "too many clients: at most " + std::to_string(s_.options.max_clients) +
                           " (taut bridge --max-clients)\n");
      }
      stream_.expires_never();
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), s_);
      s_.sessions.push_back(ws);
      ws->run(std::move(req_));
      return;
    }
    ++s_.http_requests;
    if (req_.method() != http::verb::get && req_.method() != http::verb::head) {
      return respond(http::status::method_not_allowed, "only GET is served\n");
    }
    std::string path(req_.target());
    if (const auto q = path.find('?'); q != std::string::npos) path.resize(q);
    const auto it = s_.options.files.find(path);
    if (it == s_.options.files.end()) {
      return respond(http::status::not_found, "no such page: " + path + "\n");
    }
    respond(http::status::ok, std::string(it->second.body), it->second.content_type);
  }

  void respond(http::status status, std::string body,
               const std::string& type = "text/plain; charset=utf-8") {
    res_ = {status, req_.version()};
    res_.set(http::field::server, s_.options.name);
    res_.set(http::field::content_type, type);
    res_.set(http::field::cache_control, "no-store");
    res_.keep_alive(false);
    if (req_.method() != http::verb::head) res_.body() = std::move(body);
    res_.prepare_payload();
    http::async_write(stream_, res_, [self = shared_from_this()](error_code, std::size_t) {
      error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  beast::tcp_stream stream_;
  Server::Impl& s_;
  beast::flat_buffer buffer_;
  http::request_parser<http::string_body> parser_;
  http::request<http::string_body> req_;
  http::response<http::string_body> res_;
};

}  // namespace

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
    if (http_sessions < kMaxHttpSessions) {
      std::make_shared<HttpSession>(std::move(socket), *this)->run();
    }  // else the socket closes here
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

Server::Server(ServerOptions options, std::vector<Channel> channels)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.channels = std::move(channels);
  for (const Channel& c : m.channels) m.channel_ids.insert(c.id);
  m.advertisement = advertise(m.channels);
  m.session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch() /
                                std::chrono::milliseconds(1));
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

ServerStats Server::stats() const {
  const Impl& m = *impl_;
  return {m.clients.load(),      m.clients_total.load(), m.clients_refused.load(),
          m.sent.load(),         m.dropped.load(),       m.bytes.load(),
          m.bad_requests.load(), m.http_requests.load()};
}

}  // namespace taut::foxglove
