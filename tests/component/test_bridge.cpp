// taut bridge between real processes: a scripted publisher on the test's domain, the bridge,
// and outside clients (Foxglove's own WebSocket client under Node, tests/js/bridge_client.mjs;
// raw HTTP over a socket).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "common/dds/topics.hpp"
#include "dds_fixture.hpp"
#include "tests/support/raw_http.hpp"

namespace taut {
namespace {
using nlohmann::json;
using test::http;
using test::Process;

// The bridge's resident memory whatever its clients do (docs/live-view.md, "Limits").
constexpr long kBridgeRssBoundKb = 64 * 1024;

// The port `taut bridge --port 0` printed, or 0.
int bridge_port(const Process& bridge) {
  std::smatch m;
  const std::string out = bridge.out();
  static const std::regex kUrl("ws://127\\.0\\.0\\.1:([0-9]+)");
  return std::regex_search(out, m, kUrl) ? std::stoi(m[1]) : 0;
}

std::unique_ptr<Process> start_bridge(int domain, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {test::bin("taut"),      "bridge", "--domain",
                                   std::to_string(domain), "--port", "0"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto p = std::make_unique<Process>(argv);
  EXPECT_TRUE(test::wait_until([&] { return bridge_port(*p) > 0 || !p->running(); }, 20))
      << p->out() << p->err();
  return p;
}

json run_client_at(const std::string& url, double seconds, bool stall = false) {
  std::vector<std::string> argv = {"/usr/bin/env", "node",
                                   std::string(TAUT_JS_DIR) + "/bridge_client.mjs", url,
                                   std::to_string(seconds)};
  if (stall) argv.push_back("--stall");
  const auto r = test::run(argv, seconds + 60);
  EXPECT_EQ(r.code, 0) << r.err;
  return json::parse(r.out.empty() ? "{}" : r.out);
}

json run_client(int port, double seconds, bool stall = false) {
  return run_client_at("ws://127.0.0.1:" + std::to_string(port), seconds, stall);
}

// Kilobytes of resident memory of `pid` (VmRSS), or -1.
long rss_kb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// taut-test-peer publishing every topic on `domain` (`extra`: its rate and sizes), once it says so.
std::unique_ptr<Process> start_peer(int domain, std::vector<std::string> extra) {
  std::vector<std::string> argv = {test::bin("taut-test-peer"), "publish-all", "--domain",
                                   std::to_string(domain)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto p = std::make_unique<Process>(argv);
  EXPECT_TRUE(
      test::wait_until([&] { return p->out().find("publishing") != std::string::npos; }, 20));
  return p;
}

// The bridge's newest line matching `re` (its counters, printed each --stats-every and at
// exit): the match, or none.
std::smatch last_match(const std::string& out, const std::regex& re) {
  std::smatch last;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
       ++it)
    last = *it;
  return last;
}

TEST(Bridge, AdvertisesEveryTopicAndForwardsItAtThePublishedRate) {
  const int domain = test::private_domain(31);
  const auto peer = start_peer(domain, {"--rate", "10"});
  auto bridge = start_bridge(domain, {"--datum", "43.1,5.9"});
  const int port = bridge_port(*bridge);
  ASSERT_GT(port, 0);
  const json got = run_client(port, 6.0);
  ASSERT_TRUE(got.contains("channels")) << got.dump();
  EXPECT_EQ(got["serverInfo"]["capabilities"].size(), 0u) << "clients must not publish";
  EXPECT_TRUE(got["statuses"].empty()) << got["statuses"].dump();
  for (const auto& t : dds::topics::kAll) {
    SCOPED_TRACE(std::string(t.name));
    const std::string topic(t.name);
    ASSERT_TRUE(got["channels"].contains(topic));
    const json& c = got["channels"][topic];
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "omgidl");
    EXPECT_EQ(c["schemaName"], std::string(t.type_name));
    EXPECT_EQ(c["firstError"], "");
    EXPECT_EQ(c["decodeFailures"], 0);
    // Published at 10 Hz: the rate between the first and last message received.
    const double n = c["messages"].get<double>();
    const double span = c["lastS"].get<double>() - c["firstS"].get<double>();
    ASSERT_GE(n, 10) << c.dump();
    const double rate = (n - 1) / span;
    EXPECT_GT(rate, 6.0) << c.dump();
    EXPECT_LT(rate, 14.0) << c.dump();
  }
  for (const char* topic :
       {"/scene/obstacles", "/scene/c_obstacles", "/scene/known_area", "/scene/sonar_fan",
        "/scene/path", "/scene/goal", "/scene/vehicle", "/scene/track", "/scene/current", "/tf",
        "/location", "/health", "/status"}) {
    SCOPED_TRACE(topic);
    ASSERT_TRUE(got["channels"].contains(topic));
    const json& c = got["channels"][topic];
    EXPECT_EQ(c["encoding"], "json");
    EXPECT_EQ(c["schemaEncoding"], "jsonschema");
    EXPECT_GE(c["messages"].get<int>(), 1) << c.dump();
    EXPECT_EQ(c["decodeFailures"], 0) << c.dump();
  }
  // The vehicle's layers follow VehicleState (10 Hz here, under the 10 Hz scene cap).
  EXPECT_GE(got["channels"]["/tf"]["messages"].get<int>(), 30);
  bridge->signal(SIGTERM);
  EXPECT_EQ(bridge->wait(20), 0) << bridge->err();
  EXPECT_NE(bridge->out().find("(0 refused)"), std::string::npos) << bridge->out();
}

TEST(Bridge, SlowClientDoesNotGrowTheBridgeAndAFastOneKeepsItsRate) {
  const int domain = test::private_domain(32);
  // Sonar images of about 100 kB at 30 Hz (3 MB/s): a queue per client would grow by that.
  const auto peer = start_peer(domain, {"--rate", "30", "--sonar-bins", "25000"});
  auto bridge = start_bridge(domain);
  const int port = bridge_port(*bridge);
  ASSERT_GT(port, 0);
  const auto t0 = std::chrono::steady_clock::now();
  json slow, fast;
  std::thread slow_client([&] { slow = run_client(port, 24.0, /*stall=*/true); });
  // Memory once the slow client's socket buffers are full, and 12 s (36 MB of images) later.
  ASSERT_TRUE(test::wait_until([&] { return test::since(t0) > 8; }, 30));
  const long before = rss_kb(bridge->pid());
  std::thread fast_client([&] { fast = run_client(port, 12.0); });
  fast_client.join();
  const long after = rss_kb(bridge->pid());
  slow_client.join();
  ASSERT_GT(before, 0);
  std::printf("bridge VmRSS: %ld kB at 8 s, %ld kB 12 s later\n", before, after);
  EXPECT_LT(after - before, 16 * 1024) << "the bridge grows with a slow client";
  const json& images = fast["channels"]["taut/sonar_image"];
  const double n = images["messages"].get<double>();
  ASSERT_GE(n, 10) << images.dump();
  const double rate = (n - 1) / (images["lastS"].get<double>() - images["firstS"].get<double>());
  EXPECT_GT(rate, 10.0) << "a fast client beside a slow one: " << images.dump();
  EXPECT_EQ(images["decodeFailures"], 0);
  // The slow client took a few messages, then nothing: fewer than half the images published.
  EXPECT_LT(slow["channels"]["taut/sonar_image"]["messages"].get<double>(), 24 * 30 / 2.0);
  bridge->signal(SIGTERM);
  EXPECT_EQ(bridge->wait(20), 0) << bridge->err();
  const std::string out = bridge->out();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("([0-9]+) dropped for slow clients"))) << out;
  EXPECT_GT(std::stol(m[1]), 100) << out;
}

TEST(Bridge, ServesThePageAndRefusesWhatItDoesNotOffer) {
  const int domain = test::private_domain(33);
  auto bridge = start_bridge(domain, {"--max-clients", "1"});
  const int port = bridge_port(*bridge);
  ASSERT_GT(port, 0);
  const std::string page = http(port, "GET / HTTP/1.1\r\nHost: t\r\n\r\n");
  EXPECT_EQ(page.rfind("HTTP/1.1 200", 0), 0u) << page.substr(0, 200);
  EXPECT_NE(page.find("Taut live map"), std::string::npos);
  EXPECT_NE(page.find("text/html"), std::string::npos);
  const std::string script = http(port, "GET /map.js HTTP/1.1\r\nHost: t\r\n\r\n");
  EXPECT_NE(script.find("foxglove.websocket.v1"), std::string::npos);
  EXPECT_EQ(http(port, "GET /etc/passwd HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 404", 0), 0u);
  EXPECT_EQ(http(port, "POST / HTTP/1.1\r\nHost: t\r\nContent-Length: 0\r\n\r\n")
                .rfind("HTTP/1.1 405", 0),
            0u);
  const std::string self = "127.0.0.1:" + std::to_string(port);
  auto upgrade_to = [](const std::string& host) {
    return "GET / HTTP/1.1\r\nHost: " + host +
           "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
           "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";
  };
  const std::string upgrade = upgrade_to(self);
  const std::string plain = http(port, upgrade + "\r\n");
  EXPECT_EQ(plain.rfind("HTTP/1.1 400", 0), 0u) << plain;
  EXPECT_NE(plain.find("foxglove.websocket.v1 only"), std::string::npos) << plain;
  // A page of another site in the operator's browser may not read the mission; the bridge's
  // own page may.
  const std::string with_protocol = upgrade + "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n";
  const std::string foreign = http(port, with_protocol + "Origin: http://evil.example\r\n\r\n");
  EXPECT_EQ(foreign.rfind("HTTP/1.1 403", 0), 0u) << foreign;
  // A sandboxed iframe on any page ("null"), a local file, and Foxglove's name over plain http.
  for (const char* origin :
       {"null", "file://", "file:///home/op/x.html", "http://app.foxglove.dev"}) {
    const std::string r = http(port, with_protocol + "Origin: " + origin + "\r\n\r\n");
    EXPECT_EQ(r.rfind("HTTP/1.1 403", 0), 0u) << origin << ": " << r;
  }
  // DNS rebinding: another site's name pointed at this machine is "same origin" with itself,
  // but its Host is a name, not this server's address.
  for (const std::string& host : {"evil.example:" + std::to_string(port), std::string("t"),
                                  "127.0.0.1:" + std::to_string(port + 1)}) {
    const std::string r =
        http(port, upgrade_to(host) + "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n" +
                       "Origin: http://" + host + "\r\n\r\n");
    EXPECT_EQ(r.rfind("HTTP/1.1 403", 0), 0u) << host << ": " << r;
  }
  const int own = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(own, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string same = with_protocol + "Origin: http://" + self + "\r\n\r\n";
  ASSERT_EQ(::send(own, same.data(), same.size(), 0), static_cast<ssize_t>(same.size()));
  char reply[512] = {};
  ASSERT_GT(::recv(own, reply, sizeof reply - 1, 0), 12);
  EXPECT_EQ(std::string(reply).rfind("HTTP/1.1 101", 0), 0u) << reply;
  ::close(own);

  // Garbage is answered, never fatal: the bridge still serves after it.
  EXPECT_EQ(http(port, "\x01\x02 not http\r\n\r\n").find("HTTP/1.1 200"), std::string::npos);
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 200", 0), 0u);
  EXPECT_TRUE(bridge->running());
  // Port in use: named.
  const auto taken = test::run({test::bin("taut"), "bridge", "--domain", std::to_string(domain),
                                "--port", std::to_string(port)},
                               30);
  EXPECT_EQ(taken.code, 2);
  EXPECT_NE(taken.err.find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << taken.err;
  // taut run --view says so before it flies, not only in the bridge's log.
  const auto run = test::run(
      {test::bin("taut"), "run", std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml",
       "--view", "--view-port", std::to_string(port), "--domain", std::to_string(domain)},
      30);
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("--view-port " + std::to_string(port) +
                         ": cannot listen on 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << run.err;
  const auto bad = test::run({test::bin("taut"), "bridge", "--datum", "91,0"}, 30);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--datum"), std::string::npos) << bad.err;
  bridge->signal(SIGTERM);
  EXPECT_EQ(bridge->wait(20), 0) << bridge->err();
}

TEST(Bridge, BeyondLoopbackItNeedsTheTokenItPrints) {
  const int domain = test::private_domain(35);
  Process bridge({test::bin("taut"), "bridge", "--domain", std::to_string(domain), "--port", "0",
                  "--bind", "0.0.0.0"});
  static const std::regex kUrl("ws://0\\.0\\.0\\.0:([0-9]+)/\\?token=([0-9a-f]{32})");
  std::smatch m;
  std::string out;
  ASSERT_TRUE(test::wait_until(
      [&] { return std::regex_search(out = bridge.out(), m, kUrl) || !bridge.running(); }, 20))
      << bridge.out() << bridge.err();
  ASSERT_TRUE(bridge.running()) << bridge.err();
  const int port = std::stoi(m[1]);
  const std::string token = m[2];
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 401", 0), 0u);
  EXPECT_EQ(http(port, "GET /map.js HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 401", 0), 0u);
  EXPECT_EQ(
      http(port, "GET /?token=" + token + " HTTP/1.1\r\nHost: t\r\n\r\n").rfind("HTTP/1.1 200", 0),
      0u);
  // Foxglove's own client with the printed address gets the advertisement; without, nothing.
  const json with = run_client_at("ws://127.0.0.1:" + std::to_string(port) + "/?token=" + token, 2);
  EXPECT_TRUE(with.contains("channels") && with["channels"].size() == dds::topics::kAll.size() + 13)
      << with.dump();
  const json without = run_client_at("ws://127.0.0.1:" + std::to_string(port) + "/", 2);
  EXPECT_TRUE(without["channels"].empty()) << without.dump();
  bridge.signal(SIGTERM);
  EXPECT_EQ(bridge.wait(20), 0) << bridge.err();
  EXPECT_NE(bridge.out().find("3 without the token"), std::string::npos) << bridge.out();
  // --no-auth serves without one, and says what that means.
  Process open({test::bin("taut"), "bridge", "--domain", std::to_string(domain), "--port", "0",
                "--bind", "0.0.0.0", "--no-auth"});
  ASSERT_TRUE(
      test::wait_until([&] { return open.out().find("ws://0.0.0.0:") != std::string::npos; }, 20));
  EXPECT_EQ(open.out().find("token="), std::string::npos) << open.out();
  EXPECT_NE(open.err().find("warning: --no-auth on 0.0.0.0"), std::string::npos) << open.err();
  open.signal(SIGTERM);
  EXPECT_EQ(open.wait(20), 0);
}

// The WebSocket upgrade a Foxglove client sends to 127.0.0.1:port.
std::string upgrade_request(int port) {
  return "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
         "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
         "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
         "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
}

// A client's text frame: masked, as a client's must be (the key 0 leaves the text as it is).
std::string client_text_frame(const std::string& text) {
  std::string f(1, '\x81');
  const std::size_t n = text.size();
  if (n < 126) {
    f += static_cast<char>(0x80 | n);
  } else {
    f += static_cast<char>(0x80 | 126);
    f += static_cast<char>(n >> 8);
    f += static_cast<char>(n & 0xff);
  }
  f.append(4, '\0');
  return f + text;
}

// A WebSocket opened by hand that will misbehave: the socket, or -1 if the upgrade failed.
int raw_websocket(int port) {
  const int fd = test::connect_loopback(port);
  if (fd < 0 || !test::send_all(fd, upgrade_request(port))) return -1;
  std::string got;
  char c = 0;
  while (got.find("\r\n\r\n") == std::string::npos && ::recv(fd, &c, 1, 0) == 1) got += c;
  if (got.rfind("HTTP/1.1 101", 0) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// The bridge's "clients N now" from its last --stats-every line, or -1.
long clients_now(const Process& bridge) {
  static const std::regex kNow("clients ([0-9]+) now");
  const std::string out = bridge.out();  // the match points into it
  const std::smatch m = last_match(out, kNow);
  return m.empty() ? -1 : std::stol(m[1]);
}

// The rate [Hz] at which a normal client got /tf (published at 10 Hz) over `seconds`.
double tf_rate(int port, double seconds) {
  const json got = run_client(port, seconds);
  const json& c = got["channels"]["/tf"];
  const double n = c.value("messages", 0.0);
  if (n < 2) return 0;
  return (n - 1) / (c["lastS"].get<double>() - c["firstS"].get<double>());
}

// Each hostile client of docs/live-view.md's "Limits" in turn, beside a normal client that
// must keep the rate it has alone, with the bridge inside its memory bound all along.
TEST(Bridge, HostileClientsLeaveANormalOneItsRateAndTheBridgeItsMemory) {
  const int domain = test::private_domain(34);
  const auto peer = start_peer(domain, {"--rate", "10"});
  auto bridge = start_bridge(domain, {"--client-timeout", "2", "--stats-every", "0.25"});
  const int port = bridge_port(*bridge);
  ASSERT_GT(port, 0);
  const double alone = tf_rate(port, 4);
  const long base_kb = rss_kb(bridge->pid());
  std::printf("alone: /tf at %.1f Hz, bridge VmRSS %ld kB\n", alone, base_kb);
  ASSERT_GT(alone, 6.0);
  long peak_kb = base_kb;
  auto beside = [&](const char* attack) {
    SCOPED_TRACE(attack);
    const double rate = tf_rate(port, 4);
    const long kb = rss_kb(bridge->pid());
    peak_kb = std::max(peak_kb, kb);
    std::printf("%s: /tf at %.1f Hz, bridge VmRSS %ld kB\n", attack, rate, kb);
    EXPECT_GT(rate, 0.8 * alone) << "alone: " << alone << " Hz";
    EXPECT_TRUE(bridge->running());
  };
  auto close_all = [](std::vector<int>& fds) {
    for (int fd : fds) ::close(fd);
    fds.clear();
  };
  std::vector<int> held;
  // 200 connections that send nothing, and 200 that send half a request and stop.
  for (int i = 0; i < 400; ++i) {
    const int fd = test::connect_loopback(port);
    ASSERT_GE(fd, 0);
    if (i % 2) {
      ASSERT_TRUE(test::send_all(fd, "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-a: "));
    }
    held.push_back(fd);
  }
  beside("400 idle and slow HTTP connections");
  close_all(held);
  // 150 POSTs announcing 1 MB each, 64 kB of it sent.
  for (int i = 0; i < 150; ++i) {
    const int fd = test::connect_loopback(port);
    ASSERT_GE(fd, 0);
    test::send_all(fd, "POST / HTTP/1.1\r\nHost: t\r\nContent-Length: 1048576\r\n\r\n" +
                           std::string(64 * 1024, 'b'));
    held.push_back(fd);
  }
  beside("150 stalled POST bodies");
  close_all(held);
  // 20 WebSockets that never read (so answer no ping): 16 are served, 4 told "server full",
  // and the 16 closed within the client timeout, which lets the normal client in.
  for (int i = 0; i < 20; ++i) {
    const int fd = raw_websocket(port);
    ASSERT_GE(fd, 0);
    held.push_back(fd);
  }
  ASSERT_TRUE(test::wait_until([&] { return clients_now(*bridge) == 16; }, 10))
      << clients_now(*bridge);
  ASSERT_TRUE(test::wait_until([&] { return clients_now(*bridge) == 0; }, 10))
      << clients_now(*bridge);
  beside("20 silent WebSockets, closed");
  close_all(held);
  // 300 subscriptions to the sonar image from one client (one is taken), and a client that
  // subscribes to every channel and never reads.
  const int many = raw_websocket(port);
  ASSERT_GE(many, 0);
  std::string subs;
  for (int id = 1; id <= 300; ++id)
    subs += (subs.empty() ? "" : ",") + std::string("{\"id\":") + std::to_string(id) +
            ",\"channelId\":2}";
  ASSERT_TRUE(test::send_all(
      many, client_text_frame("{\"op\":\"subscribe\",\"subscriptions\":[" + subs + "]}")));
  held.push_back(many);
  const int never = raw_websocket(port);
  ASSERT_GE(never, 0);
  subs.clear();
  for (int id = 1; id <= 20; ++id)
    subs += (subs.empty() ? "" : ",") + std::string("{\"id\":") + std::to_string(id) +
            ",\"channelId\":" + std::to_string(id) + "}";
  ASSERT_TRUE(test::send_all(
      never, client_text_frame("{\"op\":\"subscribe\",\"subscriptions\":[" + subs + "]}")));
  held.push_back(never);
  beside("300 subscriptions, and a client that never reads");
  close_all(held);
  std::printf("bridge VmRSS: %ld kB alone, %ld kB at most beside hostile clients\n", base_kb,
              peak_kb);
  EXPECT_LT(peak_kb, kBridgeRssBoundKb) << "the bound stated in docs/live-view.md";
  bridge->signal(SIGTERM);
  EXPECT_EQ(bridge->wait(20), 0) << bridge->err();
  // The counters at exit: the last line.
  const std::string out = bridge->out();
  static const std::regex kCounts("([0-9]+) refused, ([0-9]+) timed out");
  const std::smatch m = last_match(out, kCounts);
  const long refused = m.empty() ? -1 : std::stol(m[1]);
  const long timed_out = m.empty() ? -1 : std::stol(m[2]);
  EXPECT_GE(refused, 4) << "server full: " << out.substr(out.size() > 400 ? out.size() - 400 : 0);
  EXPECT_GE(timed_out, 18) << "16 silent, and the two that never read";
}

}  // namespace
}  // namespace taut
