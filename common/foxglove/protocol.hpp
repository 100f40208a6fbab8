#pragma once
// The Foxglove WebSocket protocol (foxglove/ws-protocol, docs/spec.md, subprotocol
// "foxglove.websocket.v1"), server side: the JSON texts a server sends, the header of a binary
// Message Data frame, and the client's requests parsed and checked. Pure: no I/O.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace taut::foxglove {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

// One channel a server advertises.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         // message encoding: "cdr", "json"
  std::string schema_name;      // e.g. "taut::msg::VehicleState", "foxglove.SceneUpdate"
  std::string schema;           // the schema text
  std::string schema_encoding;  // "omgidl", "jsonschema"
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// {"op":"serverInfo"}: no capability (a client can neither publish nor call anything).
std::string server_info(std::string_view name, std::string_view session_id);
std::string advertise(const std::vector<Channel>& channels);
std::string status(StatusLevel level, std::string_view message);

// The 13 bytes before a Message Data frame's payload: opcode 0x01, subscription id (u32) and
// receive timestamp (u64, ns), little endian.
std::array<std::uint8_t, 13> message_data_header(std::uint32_t subscription_id,
                                                 std::uint64_t receive_ns);

// A client's text frame. A request the server cannot take is kind kInvalid with why.
struct ClientRequest {
  enum class Kind { kSubscribe, kUnsubscribe, kInvalid } kind = Kind::kInvalid;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (subscription, channel)
  std::vector<std::uint32_t> unsubscriptions;                          // subscription ids
  std::string why;
};
ClientRequest parse_client_request(std::string_view text);

}  // namespace taut::foxglove
