#pragma once
// A Foxglove WebSocket server (protocol.hpp) on Boost.Beast, with static files served over
// HTTP on the same port (the live page). One I/O thread of its own; publish() may be called
// from any thread.
//
// Memory and CPU stay bounded whatever the clients do:
// - A client holds one subscription per channel, and at most one message per subscription
//   waiting to be sent, the newest; a newer one replaces it (counted as dropped). A slow
//   client, or one over its byte rate (max_client_rate), sees fewer messages, never older
//   ones, and never grows the server. Payloads are shared between clients, not copied.
// - Clients beyond max_clients are told "server full" (a status, then close code 1013).
// - A WebSocket client is closed when it answers no ping, has a message stuck in its socket,
//   or subscribes to nothing, for client_timeout_s.
// - An HTTP request is read as far as its header (8 kB at most), never its body, and must
//   arrive within http_timeout_s; beyond max_http connections being read, the oldest is closed.
// A new subscription gets the channel's newest message at once (one kept per channel), so
// what changes rarely is shown without waiting for its next change.
// Who may connect (access.hpp): a Host that is an address, not a DNS name; an Origin of this
// server or Foxglove's web app; the token, when one is set; TLS, when a certificate is given.

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/foxglove/protocol.hpp"

namespace taut::foxglove {

struct StaticFile {
  std::string content_type;
  std::string_view body;  // must outlive the server (e.g. text embedded in the binary)
};

struct ServerOptions {
  std::string bind = "127.0.0.1";  // address to listen on; "0.0.0.0" for every interface
  std::uint16_t port = 8765;       // 0: any free port (see Server::port())
  std::size_t max_clients = 16;    // WebSocket clients served at once
  std::size_t max_http = 64;       // HTTP connections being read at once
  double client_timeout_s = 10;    // see above
  double http_timeout_s = 5;       // to send a request's header (and the TLS handshake)
  double max_client_rate = 16e6;   // [bytes/s] sent to one client at most (0: no cap)
  std::string token;               // when set, every request must present it (access.hpp)
  std::string tls_cert, tls_key;   // PEM files: serve https and wss only
  std::string name = "taut bridge";
  std::map<std::string, StaticFile> files;  // HTTP GET path ("/", "/map.js") -> file
};

struct ServerStats {
  std::uint64_t clients = 0;            // WebSocket clients connected now
  std::uint64_t clients_total = 0;      // accepted since start
  std::uint64_t clients_refused = 0;    // over max_clients, forbidden, or without the subprotocol
  std::uint64_t clients_timed_out = 0;  // closed for a silent, stuck or idle client
  std::uint64_t messages_sent = 0;      // Message Data frames written
  std::uint64_t messages_dropped = 0;   // replaced by a newer one before a slow client took it
  std::uint64_t bytes_sent = 0;         // payload bytes of those frames
  std::uint64_t bad_requests = 0;       // client text frames refused (answered with a status)
  std::uint64_t http_requests = 0;      // static file requests (any answer)
  std::uint64_t http_dropped = 0;       // closed before a whole header came: slow, or crowded out
  std::uint64_t unauthorized = 0;       // requests and upgrades without the token (401)
};

class Server {
 public:
  // Listens at once; throws std::runtime_error naming the address and port when it cannot,
  // or the certificate or key file when TLS cannot start with them.
  Server(ServerOptions options, std::vector<Channel> channels);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  // Hands `payload` to every subscription of `channel` (an advertised id; others are ignored).
  void publish(std::uint32_t channel, std::uint64_t receive_ns,
               std::shared_ptr<const std::string> payload);
  ServerStats stats() const;
  // Sends each client what waits for it, then closes it with code 1001 (going away) and
  // `reason`; returns when every client is closed or after `timeout_s`. Nothing is accepted
  // after it.
  void shutdown(const std::string& reason, double timeout_s);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace taut::foxglove
