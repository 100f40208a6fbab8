// taut bridge: the mission live in Foxglove and in a browser (tools/bridge).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "commands.hpp"
#include "common/foxglove/access.hpp"
#include "tool_support.hpp"
#include "tools/bridge/bridge.hpp"
#include "tools/bridge/web_files.hpp"

namespace taut::cli {

namespace {
void print_stats(const bridge::BridgeStats& s) {
  std::printf(
      "taut bridge: %llu samples taken (%llu refused), %llu scene messages; clients %llu now, "
      "%llu in all, %llu refused, %llu timed out, %llu without the token; %llu messages sent "
      "(%.1f MB), %llu dropped for slow clients; %llu HTTP requests, %llu dropped unread\n",
      static_cast<unsigned long long>(s.samples), static_cast<unsigned long long>(s.refused),
      static_cast<unsigned long long>(s.scene_messages),
      static_cast<unsigned long long>(s.server.clients),
      static_cast<unsigned long long>(s.server.clients_total),
      static_cast<unsigned long long>(s.server.clients_refused),
      static_cast<unsigned long long>(s.server.clients_timed_out),
      static_cast<unsigned long long>(s.server.unauthorized),
      static_cast<unsigned long long>(s.server.messages_sent),
      static_cast<double>(s.server.bytes_sent) / 1e6,
      static_cast<unsigned long long>(s.server.messages_dropped),
      static_cast<unsigned long long>(s.server.http_requests),
      static_cast<unsigned long long>(s.server.http_dropped));
  std::fflush(stdout);
}
}  // namespace

int bridge_run(const std::vector<std::string>& args) {
  util::Args a;
  a.integer("port", "N", "TCP port of the WebSocket and the page (0: any free port)", "8765", 0,
            65535)
      .option("bind", "ADDR", "address to listen on (0.0.0.0: every interface)", "127.0.0.1")
      .integer("max-clients", "N", "WebSocket clients served at once (more are told 'server full')",
               "16", 1, 1024)
      .number("client-timeout", "S",
              "close a WebSocket client that answers no ping, cannot take its messages or "
              "subscribes to nothing for S seconds",
              "10", 0.5, 3600.0)
      .number("max-client-rate", "MB/S",
              "bytes sent to one client per second at most [MB/s]; beyond, its oldest waiting "
              "messages are replaced by newer ones (0: no cap)",
              "16", 0.0, 10000.0)
      .flag("no-auth",
            "serve beyond loopback without a token (anyone who reaches the port sees the mission)")
      .option("tls-cert", "FILE", "serve https and wss with this PEM certificate (chain)")
      .option("tls-key", "FILE", "the certificate's PEM private key")
      .option("datum", "LAT,LON",
              "latitude and longitude [deg] of the mission's NED origin, for /location "
              "(default: the MissionGoal's datum, if it has one)")
      .number("scene-hz", "HZ", "highest rate of each scene channel [Hz, wall]", "10", 0.1, 100.0)
      .number("stats-every", "S", "print the bridge's counters every S seconds (0: at exit only)",
              "0", 0.0, 1000000.0);
  if (int rc = parse_or_exit(
          a, args, "taut bridge [options]",
          "Serves every Taut topic of the domain and the mission's scene over the Foxglove "
          "WebSocket protocol (ws://ADDR:PORT, for Foxglove's 3D, Map and Plot panels; layout in "
          "deploy/foxglove), and a live map page at http://ADDR:PORT/. It only reads: it "
          "creates no DDS writer, and clients cannot publish.\nServing beyond loopback needs a "
          "token: one is made at start (or taken from TAUT_BRIDGE_TOKEN) and printed in the "
          "addresses; every request must carry it (?token=, a cookie the page sets, or "
          "Authorization: Bearer). --no-auth serves without one. See docs/live-view.md.");
      rc >= 0) {
    return rc;
  }
  bridge::BridgeOptions o;
  o.server.bind = a.get("bind");
  o.server.port = static_cast<std::uint16_t>(a.get_int("port"));
  o.server.max_clients = static_cast<std::size_t>(a.get_int("max-clients"));
  o.server.client_timeout_s = a.get_double("client-timeout");
  o.server.max_client_rate = a.get_double("max-client-rate") * 1e6;
  o.server.tls_cert = a.get("tls-cert");
  o.server.tls_key = a.get("tls-key");
  if (o.server.tls_cert.empty() != o.server.tls_key.empty()) {
    std::fprintf(stderr, "taut bridge: --tls-cert and --tls-key go together\n");
    return 2;
  }
  if (!foxglove::is_loopback(o.server.bind) && !a.has("no-auth")) {
    const char* given = std::getenv("TAUT_BRIDGE_TOKEN");
    o.server.token = given && *given ? given : foxglove::make_token();
  } else if (!foxglove::is_loopback(o.server.bind)) {
    std::fprintf(stderr,
                 "taut bridge: warning: --no-auth on %s: anyone who reaches the port sees every "
                 "topic, the sonar images and the mission's position\n",
                 o.server.bind.c_str());
  }
  o.server.files = bridge::web_files();
  o.scene_hz = a.get_double("scene-hz");
  if (!a.get("datum").empty()) {
    double lat = 0, lon = 0;
    if (!parse_pair(a.get("datum"), lat, lon) || std::abs(lat) > 90 || std::abs(lon) > 180) {
      std::fprintf(stderr,
                   "taut bridge: --datum: expected LAT,LON in degrees (|LAT| <= 90, |LON| <= "
                   "180), got '%s'\n",
                   a.get("datum").c_str());
      return 2;
    }
    o.datum = bridge::Datum{lat, lon};
  }
  try {
    auto participant = tool_participant(a, "taut-bridge");
    DataSignal data;
    bridge::Bridge b(*participant, o, data.callback());
    const bool tls = !o.server.tls_cert.empty();
    const std::string query = o.server.token.empty() ? "" : "?token=" + o.server.token;
    std::printf("taut bridge: live map at %s://%s:%u/%s ; Foxglove: open %s://%s:%u/%s\n",
                tls ? "https" : "http", o.server.bind.c_str(), b.port(), query.c_str(),
                tls ? "wss" : "ws", o.server.bind.c_str(), b.port(), query.c_str());
    std::fflush(stdout);
    const double every = a.get_double("stats-every");
    auto next_stats = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(every));
    const auto tick = std::chrono::milliseconds(static_cast<int>(std::ceil(1000 / o.scene_hz)));
    while (!runtime::StopSignal::requested()) {
      data.clear();
      b.poll();
      if (every > 0 && std::chrono::steady_clock::now() >= next_stats) {
        print_stats(b.stats());
        next_stats += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(every));
      }
      data.wait_for(tick);
    }
    b.finish();
    print_stats(b.stats());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut bridge: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli
