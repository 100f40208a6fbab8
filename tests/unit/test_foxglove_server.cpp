// The Foxglove server's access checks (access.hpp) and its limits, with clients in this process:
// the token on HTTP and on the upgrade, TLS, one subscription per channel, "server full", silent
// and idle clients closed, a client's byte rate capped, and HTTP requests that trickle or
// announce a body.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/foxglove/access.hpp"
#include "common/foxglove/server.hpp"
#include "tests/support/process.hpp"
#include "tests/support/raw_http.hpp"

namespace taut {
namespace {
using nlohmann::json;
namespace beast = boost::beast;
namespace net = boost::asio;
namespace ssl = net::ssl;
namespace websocket = beast::websocket;
using Clock = std::chrono::steady_clock;

TEST(FoxgloveAccess, TheTokenIsTakenFromTheQueryACookieOrABearerHeader) {
  const std::string t = "0123456789abcdef0123456789abcdef";
  EXPECT_TRUE(foxglove::token_presented("/", "", "", ""));  // no token set: all pass
  EXPECT_FALSE(foxglove::token_presented("/", "", "", t));
  EXPECT_TRUE(foxglove::token_presented("/?token=" + t, "", "", t));
  EXPECT_TRUE(foxglove::token_presented("/map.js?a=1&token=" + t + "#x", "", "", t));
  EXPECT_TRUE(foxglove::token_presented("/", "theme=dark; taut_token=" + t, "", t));
  EXPECT_TRUE(foxglove::token_presented("/", "", "Bearer " + t, t));
  for (const std::string& wrong :
       {t.substr(1), t + "0", std::string(t.size(), '0'), std::string(), "?" + t}) {
    SCOPED_TRACE(wrong);
    EXPECT_FALSE(foxglove::token_presented("/?token=" + wrong, "", "", t));
    EXPECT_FALSE(foxglove::token_presented("/", "taut_token=" + wrong, "", t));
    EXPECT_FALSE(foxglove::token_presented("/", "", "Bearer " + wrong, t));
  }
  EXPECT_FALSE(foxglove::token_presented("/?xtoken=" + t, "xtaut_token=" + t, "Basic " + t, t));
}

TEST(FoxgloveAccess, TokensAreRandomHexAndLoopbackIsRecognised) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string t = foxglove::make_token();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 100u);
  for (const char* a : {"127.0.0.1", "127.1.2.3", "::1", "localhost"})
    EXPECT_TRUE(foxglove::is_loopback(a)) << a;
  for (const char* a : {"0.0.0.0", "::", "192.168.1.4", "10.0.0.1", "fe80::1", "", "loopback"})
    EXPECT_FALSE(foxglove::is_loopback(a)) << a;
}

TEST(FoxgloveAccess, HostAndOriginChecks) {
  EXPECT_TRUE(foxglove::host_allowed("127.0.0.1:8765", 8765));
  EXPECT_TRUE(foxglove::host_allowed("[::1]:8765", 8765));
  EXPECT_TRUE(foxglove::host_allowed("localhost", 8765));
  EXPECT_FALSE(foxglove::host_allowed("evil.example:8765", 8765));
  EXPECT_FALSE(foxglove::host_allowed("127.0.0.1:8766", 8765));
  EXPECT_FALSE(foxglove::host_allowed("", 8765));
  EXPECT_TRUE(foxglove::origin_allowed("", "127.0.0.1:1"));
  EXPECT_TRUE(foxglove::origin_allowed("http://127.0.0.1:1", "127.0.0.1:1"));
  EXPECT_TRUE(foxglove::origin_allowed("https://127.0.0.1:1", "127.0.0.1:1"));
  EXPECT_TRUE(foxglove::origin_allowed("https://app.foxglove.dev", "127.0.0.1:1"));
  for (const char* o : {"null", "file://", "http://app.foxglove.dev", "https://foxglove.dev.evil",
                        "http://127.0.0.1:2"})
    EXPECT_FALSE(foxglove::origin_allowed(o, "127.0.0.1:1")) << o;
}

std::shared_ptr<const std::string> text(const std::string& s) {
  return std::make_shared<const std::string>(s);
}

const std::vector<foxglove::Channel> kChannels = {{1, "a", "json", "A", "{}", "jsonschema"},
                                                  {2, "b", "json", "B", "{}", "jsonschema"}};

// A synchronous WebSocket client over `Stream` (plain TCP or TLS).
template <class Stream>
struct BasicClient {
  net::io_context ioc;
  websocket::stream<Stream> ws;
  websocket::response_type res;
  beast::error_code handshake_error;

  template <class... Layer>
  BasicClient(std::uint16_t port, const std::string& target, Layer&... layer) : ws(ioc, layer...) {
    beast::get_lowest_layer(ws).connect({net::ip::make_address("127.0.0.1"), port});
    if constexpr (!std::is_same_v<Stream, net::ip::tcp::socket>)
      ws.next_layer().handshake(ssl::stream_base::client);
    ws.set_option(websocket::stream_base::decorator([](auto& req) {
      req.set(beast::http::field::sec_websocket_protocol, std::string(foxglove::kSubprotocol));
    }));
    ws.handshake(res, "127.0.0.1:" + std::to_string(port), target, handshake_error);
  }
  std::string read(beast::error_code& ec) {
    beast::flat_buffer b;
    ws.read(b, ec);
    return beast::buffers_to_string(b.data());
  }
  std::string read() {
    beast::error_code ec;
    std::string s = read(ec);
    EXPECT_FALSE(ec) << ec.message();
    return s;
  }
  void send(const std::string& t) {
    ws.text(true);
    ws.write(net::buffer(t));
  }
};
using Client = BasicClient<net::ip::tcp::socket>;

foxglove::ServerOptions options() {
  foxglove::ServerOptions o;
  o.port = 0;
  o.files["/"] = {"text/html", "<p>page</p>"};
  return o;
}

TEST(FoxgloveServer, ATokenIsNeededOnHttpAndOnTheUpgradeWhenSet) {
  auto o = options();
  o.token = foxglove::make_token();
  foxglove::Server server(o, kChannels);
  const int port = server.port();
  EXPECT_EQ(test::http(port, "GET / HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 401", 0), 0u);
  const std::string page =
      test::http(port, "GET /?token=" + o.token + " HTTP/1.1\r\nHost: t\r\n\r\n");
  EXPECT_EQ(page.rfind("HTTP/1.1 200", 0), 0u) << page;
  EXPECT_NE(page.find("Set-Cookie: taut_token=" + o.token + "; Path=/; HttpOnly; SameSite=Strict"),
            std::string::npos)
      << page;
  EXPECT_EQ(
      test::http(port, "GET / HTTP/1.1\r\nHost: t\r\nCookie: taut_token=" + o.token + "\r\n\r\n")
          .rfind("HTTP/1.1 200", 0),
      0u);
  const std::string upgrade =
      " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
      "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: "
      "dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: "
      "foxglove.websocket.v1\r\n\r\n";
  const std::string refused = test::http(port, "GET /" + upgrade);
  EXPECT_EQ(refused.rfind("HTTP/1.1 401", 0), 0u) << refused;
  Client wrong(server.port(), "/?token=" + foxglove::make_token());
  EXPECT_TRUE(wrong.handshake_error);
  Client with(server.port(), "/?token=" + o.token);
  ASSERT_FALSE(with.handshake_error) << with.handshake_error.message();
  EXPECT_EQ(json::parse(with.read())["op"], "serverInfo");
  EXPECT_EQ(server.stats().unauthorized, 3u);
}

TEST(FoxgloveServer, ServesTlsWhenGivenACertificate) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("taut-tls-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cert = (dir / "cert.pem").string(), key = (dir / "key.pem").string();
  const auto made =
      test::run({"/usr/bin/openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt",
                 "ec_paramgen_curve:P-256", "-nodes", "-days", "1", "-subj", "/CN=127.0.0.1",
                 "-addext", "subjectAltName=IP:127.0.0.1", "-keyout", key, "-out", cert},
                60);
  ASSERT_EQ(made.code, 0) << made.err;
  auto o = options();
  o.tls_cert = cert;
  o.tls_key = key;
  foxglove::Server server(o, kChannels);
  ssl::context ctx(ssl::context::tls_client);
  ctx.load_verify_file(cert);
  ctx.set_verify_mode(ssl::verify_peer);
  {
    BasicClient<beast::ssl_stream<net::ip::tcp::socket>> c(server.port(), "/", ctx);
    ASSERT_FALSE(c.handshake_error) << c.handshake_error.message();
    EXPECT_EQ(json::parse(c.read())["op"], "serverInfo");
    EXPECT_EQ(json::parse(c.read())["op"], "advertise");
  }
  // Plain HTTP to a TLS port gets no page.
  EXPECT_EQ(test::http(server.port(), "GET / HTTP/1.1\r\nHost: t\r\n\r\n").find("200 OK"),
            std::string::npos);
  auto bad = options();
  bad.tls_cert = (dir / "missing.pem").string();
  bad.tls_key = key;
  try {
    foxglove::Server s(bad, kChannels);
    ADD_FAILURE() << "a missing certificate was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.pem"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(FoxgloveServer, OneSubscriptionPerChannel) {
  foxglove::Server server(options(), kChannels);
  Client c(server.port(), "/");
  c.read();
  c.read();
  c.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":1}]})");
  const json st = json::parse(c.read());
  EXPECT_EQ(st["op"], "status");
  EXPECT_NE(st["message"].get<std::string>().find("channel 1 is subscribed already, as 1"),
            std::string::npos)
      << st.dump();
  server.publish(1, 7, text("one"));
  const std::string m = c.read();
  EXPECT_EQ(static_cast<std::uint8_t>(m[1]), 1);
  EXPECT_EQ(m.substr(13), "one");
  // Unsubscribed, the channel may be subscribed again under another id.
  c.send(R"({"op":"unsubscribe","subscriptionIds":[1]})");
  c.send(R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":1}]})");
  const std::string again = c.read();  // the channel's newest, at once
  EXPECT_EQ(static_cast<std::uint8_t>(again[1]), 3);
  EXPECT_EQ(server.stats().bad_requests, 1u);
}

TEST(FoxgloveServer, AClientBeyondTheLimitIsToldTheServerIsFull) {
  auto o = options();
  o.max_clients = 1;
  foxglove::Server server(o, kChannels);
  Client first(server.port(), "/");
  first.read();
  Client second(server.port(), "/");
  ASSERT_FALSE(second.handshake_error);
  const json st = json::parse(second.read());
  EXPECT_EQ(st["op"], "status");
  EXPECT_NE(st["message"].get<std::string>().find("server full: at most 1 clients"),
            std::string::npos);
  beast::error_code ec;
  second.read(ec);
  EXPECT_EQ(ec, websocket::error::closed);
  EXPECT_EQ(second.ws.reason().code, websocket::close_code::try_again_later);
  EXPECT_EQ(server.stats().clients, 1u);
  EXPECT_EQ(server.stats().clients_refused, 1u);
}

TEST(FoxgloveServer, SilentStuckAndIdleClientsAreClosed) {
  auto o = options();
  o.client_timeout_s = 1;
  foxglove::Server server(o, kChannels);
  Client idle(server.port(), "/");  // reads, never subscribes
  Client silent(server.port(), "/");
  silent.read();
  silent.read();
  silent.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})");
  // ... and never reads again: it answers no ping (a Beast client answers them while reading).
  Client stuck(server.port(), "/");
  stuck.read();
  stuck.read();
  stuck.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  ASSERT_TRUE(test::wait_until([&] { return server.stats().clients == 3; }, 10));
  // 64 MB at the stuck client, which reads none of it: its socket fills and the write stalls.
  const std::string big(1 << 20, 'x');
  for (int i = 0; i < 64; ++i) server.publish(1, static_cast<std::uint64_t>(i), text(big));
  beast::error_code ec;
  while (!ec) idle.read(ec);
  EXPECT_EQ(idle.ws.reason().code, websocket::close_code::policy_error) << ec.message();
  EXPECT_EQ(std::string(idle.ws.reason().reason.data(), idle.ws.reason().reason.size()),
            "no subscription");
  ASSERT_TRUE(test::wait_until([&] { return server.stats().clients == 0; }, 30))
      << server.stats().clients;
  EXPECT_EQ(server.stats().clients_timed_out, 3u);
  // The server goes on serving.
  Client next(server.port(), "/");
  EXPECT_EQ(json::parse(next.read())["op"], "serverInfo");
}

TEST(FoxgloveServer, AClientsByteRateIsCapped) {
  auto o = options();
  o.max_client_rate = 2e6;  // bytes/s
  foxglove::Server server(o, kChannels);
  Client c(server.port(), "/");
  c.read();
  c.read();
  c.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  const std::string payload(100 * 1000, 'x');
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    while (!done) {  // 20 MB/s offered
      server.publish(1, 0, text(payload));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  std::size_t got = 0;
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < std::chrono::seconds(3)) got += c.read().size() - 13;
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  done = true;
  publisher.join();
  // At most a second's bytes at once, then the rate, plus the message that crossed it.
  EXPECT_LE(static_cast<double>(got), 2e6 * (elapsed + 1) + static_cast<double>(payload.size()))
      << elapsed;
  EXPECT_GT(got, 0u);
  EXPECT_GT(server.stats().messages_dropped, 0u);
}

TEST(FoxgloveServer, ShutdownSendsWhatWaitsThenSaysWhy) {
  foxglove::Server server(options(), kChannels);
  Client c(server.port(), "/");
  c.read();
  c.read();
  c.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  server.publish(1, 1, text("first"));
  EXPECT_EQ(c.read().substr(13), "first");  // subscribed
  server.publish(1, 2, text("last"));
  std::thread stop([&] { server.shutdown("the bridge stopped", 5.0); });
  EXPECT_EQ(c.read().substr(13), "last");
  beast::error_code ec;
  c.read(ec);
  stop.join();
  EXPECT_EQ(ec, websocket::error::closed) << ec.message();
  EXPECT_EQ(c.ws.reason().code, websocket::close_code::going_away);
  EXPECT_EQ(std::string(c.ws.reason().reason.data(), c.ws.reason().reason.size()),
            "the bridge stopped");
  EXPECT_EQ(server.stats().clients, 0u);
}

TEST(FoxgloveServer, HttpClientsThatTrickleAreDroppedAndBodiesNeverRead) {
  auto o = options();
  o.max_http = 8;
  o.http_timeout_s = 1;
  foxglove::Server server(o, kChannels);
  const int port = server.port();
  // 40 connections that start a request and never end it.
  std::vector<int> slow;
  for (int i = 0; i < 40; ++i) {
    const int fd = test::connect_loopback(port);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(test::send_all(fd, "GET / HTTP/1.1\r\nHost: t\r\nX-Slow: "));
    slow.push_back(fd);
  }
  // A normal request beside them is served.
  EXPECT_EQ(test::http(port, "GET / HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 200", 0), 0u);
  // A POST announcing 100 MB is answered at once from its header, the body never read.
  const int post = test::connect_loopback(port);
  ASSERT_TRUE(
      test::send_all(post, "POST / HTTP/1.1\r\nHost: t\r\nContent-Length: 100000000\r\n\r\n"));
  const std::string answer = test::read_to_end(post);
  EXPECT_EQ(answer.rfind("HTTP/1.1 405", 0), 0u) << answer;
  ::close(post);
  // A header over 8 kB is refused.
  EXPECT_EQ(
      test::http(port, "GET / HTTP/1.1\r\nHost: t\r\nX-Big: " + std::string(9000, 'a') + "\r\n\r\n")
          .find("200 OK"),
      std::string::npos);
  // Every slow connection is closed by the server: crowded out, or after 1 s.
  for (int fd : slow) {
    const std::string got = test::read_to_end(fd);
    EXPECT_EQ(got.find("200 OK"), std::string::npos);
    ::close(fd);
  }
  EXPECT_GE(server.stats().http_dropped, 40u);
}

}  // namespace
}  // namespace taut
