// The Foxglove WebSocket protocol texts and requests, the server with a Beast client in this
// process (handshake, advertisement, newest-only delivery, latched newest), and the scene
// messages the bridge builds from Taut samples.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/dds/msg_codec.hpp"
#include "common/foxglove/protocol.hpp"
#include "common/foxglove/server.hpp"
#include "tools/bridge/bridge.hpp"
#include "tools/bridge/scene.hpp"
#include "tools/bridge/scene_stream.hpp"

namespace taut {
namespace {
using nlohmann::json;
namespace beast = boost::beast;
namespace net = boost::asio;

TEST(FoxgloveProtocol, MessageDataHeaderIsLittleEndian) {
  const auto h = foxglove::message_data_header(0x04030201u, 0x0c0b0a0908070605ull);
  const std::array<std::uint8_t, 13> want = {1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_EQ(h, want);
}

TEST(FoxgloveProtocol, ServerTextsCarryTheSpecsFields) {
  const json info = json::parse(foxglove::server_info("b", "s1"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].empty()) << "no clientPublish: clients cannot command";
  const json adv = json::parse(
      foxglove::advertise({{7, "taut/x", "cdr", "taut::msg::X", "struct X {};", "omgidl"}}));
  ASSERT_EQ(adv["channels"].size(), 1u);
  EXPECT_EQ(adv["channels"][0]["id"], 7);
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "omgidl");
  EXPECT_EQ(json::parse(foxglove::status(foxglove::StatusLevel::kError, "no"))["level"], 2);
}

TEST(FoxgloveProtocol, ClientRequestsAreCheckedNotTrusted) {
  using Kind = foxglove::ClientRequest::Kind;
  const auto sub = foxglove::parse_client_request(
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":16},{"id":2,"channelId":3}]})");
  ASSERT_EQ(sub.kind, Kind::kSubscribe);
  EXPECT_EQ(sub.subscriptions,
            (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 16}, {2, 3}}));
  const auto unsub =
      foxglove::parse_client_request(R"({"op":"unsubscribe","subscriptionIds":[2]})");
  ASSERT_EQ(unsub.kind, Kind::kUnsubscribe);
  EXPECT_EQ(unsub.unsubscriptions, std::vector<std::uint32_t>{2});
  for (const char* bad :
       {"", "nope", "[]", R"({"op":1})", R"({"op":"subscribe"})",
        R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
        R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
        R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})",
        R"({"op":"unsubscribe","subscriptionIds":["a"]})", R"({"op":"advertise","channels":[]})",
        R"({"op":"clientAdvertise","channels":[]})"}) {
    SCOPED_TRACE(bad);
    const auto r = foxglove::parse_client_request(bad);
    EXPECT_EQ(r.kind, Kind::kInvalid);
    EXPECT_FALSE(r.why.empty());
  }
}

// A WebSocket client of the server on 127.0.0.1:port, synchronous.
struct Client {
  net::io_context ioc;
  beast::websocket::stream<net::ip::tcp::socket> ws{ioc};
  explicit Client(std::uint16_t port) {
    ws.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
    ws.set_option(beast::websocket::stream_base::decorator([](auto& req) {
      req.set(beast::http::field::sec_websocket_protocol, std::string(foxglove::kSubprotocol));
    }));
    beast::websocket::response_type res;
    ws.handshake(res, "127.0.0.1", "/");
    EXPECT_EQ(std::string(res[beast::http::field::sec_websocket_protocol]), foxglove::kSubprotocol);
  }
  std::string read() {
    beast::flat_buffer b;
    ws.read(b);
    return beast::buffers_to_string(b.data());
  }
  void send(const std::string& text) {
    ws.text(true);
    ws.write(net::buffer(text));
  }
};

std::shared_ptr<const std::string> text(const std::string& s) {
  return std::make_shared<const std::string>(s);
}

TEST(FoxgloveServer, AdvertisesThenSendsTheNewestOfEachSubscription) {
  foxglove::ServerOptions o;
  o.port = 0;
  foxglove::Server server(
      o, {{1, "a", "json", "A", "{}", "jsonschema"}, {2, "b", "json", "B", "{}", "jsonschema"}});
  server.publish(2, 5, text("b-before"));  // kept as channel b's newest
  Client c(server.port());
  EXPECT_EQ(json::parse(c.read())["op"], "serverInfo");
  const json adv = json::parse(c.read());
  ASSERT_EQ(adv["op"], "advertise");
  EXPECT_EQ(adv["channels"].size(), 2u);
  c.send(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1},{"id":11,"channelId":2}]})");
  // The new subscription to b starts with b's newest message.
  std::string first = c.read();
  ASSERT_EQ(first.size(), 13u + 8);
  EXPECT_EQ(static_cast<std::uint8_t>(first[0]), 1);
  EXPECT_EQ(static_cast<std::uint8_t>(first[1]), 11);
  EXPECT_EQ(first.substr(13), "b-before");
  server.publish(1, 42, text("a1"));
  const std::string m = c.read();
  EXPECT_EQ(static_cast<std::uint8_t>(m[1]), 10);
  EXPECT_EQ(static_cast<std::uint8_t>(m[5]), 42);
  EXPECT_EQ(m.substr(13), "a1");
  // A request the server does not take is answered with a status, and the session goes on.
  c.send(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1}]})");
  const json st = json::parse(c.read());
  EXPECT_EQ(st["op"], "status");
  EXPECT_NE(st["message"].get<std::string>().find("in use"), std::string::npos);
  c.send(R"({"op":"subscribe","subscriptions":[{"id":12,"channelId":99}]})");
  EXPECT_NE(json::parse(c.read())["message"].get<std::string>().find("no channel 99"),
            std::string::npos);
  c.send(R"({"op":"unsubscribe","subscriptionIds":[10]})");
  c.send(R"({"op":"unsubscribe","subscriptionIds":[10]})");  // answered once the first is taken
  EXPECT_NE(json::parse(c.read())["message"].get<std::string>().find("no subscription 10"),
            std::string::npos);
  server.publish(1, 43, text("a2"));  // no subscription to a any more
  server.publish(2, 44, text("b2"));
  EXPECT_EQ(c.read().substr(13), "b2");
  EXPECT_EQ(server.stats().clients, 1u);
  EXPECT_EQ(server.stats().bad_requests, 3u);
}

TEST(FoxgloveServer, AClientThatDoesNotReadGetsOnlyTheNewest) {
  foxglove::ServerOptions o;
  o.port = 0;
  foxglove::Server server(o, {{1, "big", "json", "A", "{}", "jsonschema"}});
  Client c(server.port());
  c.read();
  c.read();
  c.send(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  // Subscribed once a message of the channel comes (one published before would be latched).
  const std::string big(256 * 1024, 'x');
  for (int tries = 0; tries < 1000 && server.stats().messages_sent == 0; ++tries) {
    server.publish(1, 0, text(big + "-1"));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  while (!c.read().ends_with("x-1")) {
  }
  const std::uint64_t before = server.stats().messages_sent + server.stats().messages_dropped;
  // 400 messages of 256 kB (100 MB) to a client that reads none of them yet.
  for (int i = 0; i < 400; ++i)
    server.publish(1, static_cast<std::uint64_t>(i), text(big + std::to_string(i)));
  // Every message is handed out on the server's thread: sent, replaced while waiting, or
  // one of two not counted yet (one in the client's full socket, one waiting for it).
  for (int i = 0; i < 1000; ++i) {
    const auto s = server.stats();
    if (s.messages_dropped + s.messages_sent >= before + 398) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto s = server.stats();
  EXPECT_GT(s.messages_dropped, 300u) << "sent " << s.messages_sent;
  // Reading now, the client gets a few messages in order, the last one the newest.
  int read = 0, previous = -1;
  std::string last;
  while (!last.ends_with("x399") && read < 100) {
    last = c.read();
    if (last.ends_with("x-1")) continue;  // a second one of the warm-up, still waiting
    const int n = std::stoi(last.substr(13 + big.size()));
    EXPECT_GT(n, previous);
    previous = n;
    ++read;
  }
  EXPECT_TRUE(last.ends_with("x399")) << "read " << read;
  EXPECT_LT(read, 100);
}

TEST(BridgeScene, GeodeticFromTheDatum) {
  double lat = 0, lon = 0;
  bridge::to_geodetic({45.0, 10.0}, 1000.0, 0.0, lat, lon);
  EXPECT_NEAR(lat, 45.0 + 1000.0 / 111132.0, 1e-6);  // a degree of latitude at 45 deg: 111.13 km
  EXPECT_NEAR(lon, 10.0, 1e-12);
  bridge::to_geodetic({45.0, 10.0}, 0.0, 1000.0, lat, lon);
  EXPECT_NEAR(lon, 10.0 + 1000.0 / 78847.0, 1e-6);  // a degree of longitude at 45 deg: 78.85 km
}

TEST(BridgeScene, PathArcsAreSampledOnTheirCircleInEnu) {
  msg::PlannedPath p;
  msg::PathSegment s;
  s.kind(msg::SEGMENT_ARC);
  s.start_m().x(10);  // north of the centre
  s.start_m().y(0);
  s.center_m().x(0);
  s.center_m().y(0);
  s.radius_m(10);
  s.clockwise(true);  // on a north-up map: north, then east
  s.length_m(10 * M_PI / 2);
  s.end_m().x(0);
  s.end_m().y(10);
  p.segments().push_back(s);
  const json j = json::parse(bridge::path_scene(p, 0));
  const auto& points = j["entities"][0]["lines"][0]["points"];
  ASSERT_GE(points.size(), 10u);
  for (const auto& pt : points) {
    EXPECT_NEAR(std::hypot(pt["x"].get<double>(), pt["y"].get<double>()), 10.0, 1e-9);
    EXPECT_GE(pt["x"].get<double>(), -1e-9) << "a clockwise arc from north to east stays east";
  }
  // ENU: the start (10 m north) is y = 10, the end (10 m east) is x = 10.
  EXPECT_NEAR(points.front()["y"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(points.back()["x"].get<double>(), 10.0, 1e-9);
  for (const char* key : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts",
                          "models", "metadata"}) {
    EXPECT_TRUE(j["entities"][0][key].is_array()) << key;
  }
}

TEST(BridgeScene, HealthTableSumsDeadlineMisses) {
  std::map<std::string, msg::Health> latest;
  auto h = dds::filled_sample<msg::Health>(3);
  h.component_name("taut-planner");
  h.header().stamp_s(10);
  std::uint64_t misses = 0;
  for (auto& t : h.topics()) misses += t.deadline_misses();
  latest["vm/taut-planner"] = h;
  const json j = json::parse(bridge::health_table(latest, 12.5, 0));
  ASSERT_EQ(j["components"].size(), 1u);
  EXPECT_EQ(j["components"][0]["component"], "taut-planner");
  EXPECT_EQ(j["components"][0]["deadline_misses"].get<std::uint64_t>(), misses);
  EXPECT_DOUBLE_EQ(j["components"][0]["age_s"].get<double>(), 2.5);
}

TEST(BridgeScene, EveryChannelHasAParsableSchema) {
  const auto channels = bridge::bridge_channels();
  std::set<std::uint32_t> ids;
  for (const auto& c : channels) {
    SCOPED_TRACE(c.topic);
    EXPECT_TRUE(ids.insert(c.id).second) << "duplicate id";
    EXPECT_FALSE(c.schema.empty());
    if (c.schema_encoding == "jsonschema") {
      json parsed;
      EXPECT_NO_THROW(parsed = json::parse(c.schema));
    }
  }
  EXPECT_EQ(channels.size(), dds::topics::kAll.size() + 13);
}

TEST(BridgeScene, MissionStatusFromTheVehicleTheGoalAndThePath) {
  EXPECT_EQ(json::parse(bridge::mission_status(nullptr, nullptr, nullptr, {}, 0))["outcome"],
            "no goal");
  msg::VehicleState v;
  v.header().stamp_s(130.0);
  v.nav().x_m(100.0);
  v.nav().y_m(0.0);
  v.nav().psi_rad(-M_PI / 2);  // west
  v.u_mps(1.5);
  v.v_mps(0.2);
  v.ground_velocity_mps().x(0.3);
  v.ground_velocity_mps().y(-1.2);
  v.goal_stamp_s(10.0);
  v.goal_reached_s(-1);
  v.collided_s(-1);
  v.min_clearance_m(-1);
  msg::MissionGoal g;
  g.goal_m().x(400.0);
  g.goal_m().y(400.0);
  msg::PlannedPath p;
  p.header().stamp_s(128.0);
  p.status(msg::PathStatus::PATH_OK);
  p.cost_s(300.0);
  p.segments().resize(1);
  json j = json::parse(bridge::mission_status(&v, &g, &p, 4.0, 0));
  EXPECT_DOUBLE_EQ(j["mission_s"].get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(j["warp"].get<double>(), 4.0);
  EXPECT_NEAR(j["sog_mps"].get<double>(), std::hypot(0.3, 1.2), 1e-12);
  EXPECT_NEAR(j["stw_mps"].get<double>(), std::hypot(1.5, 0.2), 1e-12);
  EXPECT_NEAR(j["heading_deg"].get<double>(), 270.0, 1e-9);
  EXPECT_NEAR(j["goal_distance_m"].get<double>(), 500.0, 1e-9);
  EXPECT_NEAR(j["eta_s"].get<double>(), 298.0, 1e-9);  // planned 2 s ago
  EXPECT_EQ(j["planner_status"], "PATH_OK");
  EXPECT_EQ(j["outcome"], "flying");
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_TRUE(j["outcome_s"].is_null());
  v.goal_reached_s(250.0);
  v.min_clearance_m(12.5);
  p.status(msg::PathStatus::PATH_NO_PATH);
  p.reason("boxed in");
  j = json::parse(bridge::mission_status(&v, &g, &p, std::nullopt, 0));
  EXPECT_EQ(j["outcome"], "goal reached");
  EXPECT_DOUBLE_EQ(j["outcome_s"].get<double>(), 240.0);
  EXPECT_DOUBLE_EQ(j["min_clearance_m"].get<double>(), 12.5);
  EXPECT_TRUE(j["warp"].is_null());
  EXPECT_TRUE(j["eta_s"].is_null()) << "no path, no time to the goal";
  EXPECT_EQ(j["planner_reason"], "boxed in");
  v.collided_s(200.0);
  EXPECT_EQ(json::parse(bridge::mission_status(&v, &g, &p, {}, 0))["outcome"], "collision");
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {
// The scene stream: at most max_hz per channel, the map only on a new version, the track once
// a second.
TEST(SceneStream, RateLimitsAndPublishesOnlyWhatChanged) {
  bridge::SceneStream scene(std::nullopt, 10.0, 1000);
  auto vs = dds::filled_sample<msg::VehicleState>(1);
  auto map = dds::filled_sample<msg::ObstacleMap>(1);
  std::map<std::uint32_t, int> count;
  std::vector<bridge::SceneStream::Message> out;
  for (int i = 0; i < 1000; ++i) {  // 10 s at 100 Hz
    const double t = 0.01 * i;
    vs.truth().x_m(t);  // moving 1 m/s
    scene.on(vs);
    scene.on(map);  // the same version every time
    out.clear();
    scene.take(t, 0, out);
    for (const auto& m : out) ++count[m.channel];
  }
  std::map<std::string, int> by_topic;
  for (const auto& c : bridge::scene_channels()) by_topic[c.topic] = count[c.id];
  EXPECT_NEAR(by_topic["/tf"], 100, 1);  // 10 Hz over 10 s
  EXPECT_NEAR(by_topic["/scene/vehicle"], 100, 1);
  EXPECT_EQ(by_topic["/scene/obstacles"], 1) << "an unchanged map is sent once";
  EXPECT_NEAR(by_topic["/scene/track"], 10, 1);
  EXPECT_EQ(by_topic["/location"], 0) << "no datum";
  EXPECT_EQ(by_topic["/scene/goal"], 0) << "no goal";
}

// The status's warp: sim seconds per second of the clock take() is given, over the last 5 s.
TEST(SceneStream, TheWarpIsSimTimeOverTheTakersClock) {
  bridge::SceneStream scene(std::nullopt, 10.0, 1000);
  auto vs = dds::filled_sample<msg::VehicleState>(1);
  std::vector<bridge::SceneStream::Message> out;
  const auto status = std::find_if(bridge::scene_channels().begin(), bridge::scene_channels().end(),
                                   [](const auto& c) { return std::string(c.topic) == "/status"; });
  ASSERT_NE(status, bridge::scene_channels().end());
  json last;
  for (int i = 0; i < 800; ++i) {  // 8 s of the clock, sim time at 3 times its rate
    const double t = 0.01 * i;
    vs.header().stamp_s(100.0 + 3.0 * t);
    scene.on(vs);
    out.clear();
    scene.take(t, 0, out);
    for (const auto& m : out)
      if (m.channel == status->id) last = json::parse(m.json);
  }
  ASSERT_TRUE(last.contains("warp"));
  EXPECT_NEAR(last["warp"].get<double>(), 3.0, 0.1) << last.dump();
}
}  // namespace
}  // namespace taut
