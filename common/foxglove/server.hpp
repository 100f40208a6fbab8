#pragma once
// A Foxglove WebSocket server (protocol.hpp) on Boost.Beast, with static files served over
// HTTP on the same port (the live page). One I/O thread of its own; publish() may be called
// from any thread.
//
// Memory and CPU stay bounded whatever the clients do: a client holds at most one message per
// subscription waiting to be sent, the newest; a newer one replaces it (counted as dropped), so
// a slow client sees fewer messages, never older ones, and never grows the server. Payloads are
// shared between clients, not copied. Clients beyond max_clients are refused with HTTP 503.
// A new subscription gets the channel's newest message at once (one kept per channel), so
// what changes rarely is shown without waiting for its next change. A WebSocket from a web
// page of another site (its Origin neither this server nor Foxglove's web app) is refused
// (403), so a page open in the operator's browser cannot read the mission; there is no other
// authentication (bind to 127.0.0.1, the default, or tunnel).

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
  std::size_t max_clients = 16;
  std::string name = "taut bridge";
  std::map<std::string, StaticFile> files;  // HTTP GET path ("/", "/map.js") -> file
};

struct ServerStats {
  std::uint64_t clients = 0;           // WebSocket clients connected now
  std::uint64_t clients_total = 0;     // accepted since start
  std::uint64_t clients_refused = 0;   // over max_clients, or without the subprotocol
  std::uint64_t messages_sent = 0;     // Message Data frames written
  std::uint64_t messages_dropped = 0;  // replaced by a newer one before a slow client took it
  std::uint64_t bytes_sent = 0;        // payload bytes of those frames
  std::uint64_t bad_requests = 0;      // client text frames refused (answered with a status)
  std::uint64_t http_requests = 0;     // static file requests (any answer)
};

class Server {
 public:
  // Listens at once; throws std::runtime_error naming the address and port when it cannot.
  Server(ServerOptions options, std::vector<Channel> channels);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  // Hands `payload` to every subscription of `channel` (an advertised id; others are ignored).
  void publish(std::uint32_t channel, std::uint64_t receive_ns,
               std::shared_ptr<const std::string> payload);
  ServerStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace taut::foxglove
