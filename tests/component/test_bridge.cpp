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

namespace taut {
namespace {
using nlohmann::json;
using test::Process;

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

json run_client(int port, double seconds, bool stall = false) {
  std::vector<std::string> argv = {
      "/usr/bin/env", "node", std::string(TAUT_JS_DIR) + "/bridge_client.mjs",
      "ws://127.0.0.1:" + std::to_string(port), std::to_string(seconds)};
  if (stall) argv.push_back("--stall");
  const auto r = test::run(argv, seconds + 60);
  EXPECT_EQ(r.code, 0) << r.err;
  return json::parse(r.out.empty() ? "{}" : r.out);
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

// One HTTP/1.1 request to 127.0.0.1:port as written; returns the whole response.
std::string http(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string out;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::send(fd, request.data(), request.size(), 0) == static_cast<ssize_t>(request.size())) {
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;)
      out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

TEST(Bridge, AdvertisesEveryTopicAndForwardsItAtThePublishedRate) {
  const int domain = test::private_domain(31);
  Process peer({test::bin("taut-test-peer"), "publish-all", "--rate", "10", "--domain",
                std::to_string(domain)});
  ASSERT_TRUE(
      test::wait_until([&] { return peer.out().find("publishing") != std::string::npos; }, 20));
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
  for (const char* topic : {"/scene/obstacles", "/scene/c_obstacles", "/scene/known_area",
                            "/scene/sonar_fan", "/scene/path", "/scene/goal", "/scene/vehicle",
                            "/scene/track", "/scene/current", "/tf", "/location", "/health"}) {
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
  Process peer({test::bin("taut-test-peer"), "publish-all", "--rate", "30", "--sonar-bins", "25000",
                "--domain", std::to_string(domain)});
  ASSERT_TRUE(
      test::wait_until([&] { return peer.out().find("publishing") != std::string::npos; }, 20));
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
  const std::string same = "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                           "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: "
                           "13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\nOrigin: "
                           "http://127.0.0.1:" +
                           std::to_string(port) + "\r\n\r\n";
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
  const auto bad = test::run({test::bin("taut"), "bridge", "--datum", "91,0"}, 30);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--datum"), std::string::npos) << bad.err;
  bridge->signal(SIGTERM);
  EXPECT_EQ(bridge->wait(20), 0) << bridge->err();
}

}  // namespace
}  // namespace taut
