#include "common/foxglove/protocol.hpp"

#include <nlohmann/json.hpp>

namespace taut::foxglove {

using nlohmann::json;

std::string server_info(std::string_view name, std::string_view session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string status(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::array<std::uint8_t, 13> message_data_header(std::uint32_t subscription_id,
                                                 std::uint64_t receive_ns) {
  std::array<std::uint8_t, 13> h{};
  h[0] = 0x01;
  for (int i = 0; i < 4; ++i) h[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) h[5 + i] = static_cast<std::uint8_t>(receive_ns >> (8 * i));
  return h;
}

namespace {

// The unsigned 32-bit field `key` of `o`, or false.
bool get_u32(const json& o, const char* key, std::uint32_t& out) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffu) {
    return false;
  }
  out = static_cast<std::uint32_t>(it->get<std::uint64_t>());
  return true;
}

ClientRequest invalid(std::string why) {
  ClientRequest r;
  r.why = std::move(why);
  return r;
}

}  // namespace

ClientRequest parse_client_request(std::string_view text) {
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return invalid("not JSON");
  if (!j.is_object()) return invalid("not a JSON object");
  const auto op = j.find("op");
  if (op == j.end() || !op->is_string()) return invalid("no \"op\" string");
  const std::string name = op->get<std::string>();
  ClientRequest r;
  if (name == "subscribe") {
    const auto subs = j.find("subscriptions");
    if (subs == j.end() || !subs->is_array())
      return invalid("subscribe: no \"subscriptions\" array");
    for (const json& s : *subs) {
      std::uint32_t id = 0, channel = 0;
      if (!s.is_object() || !get_u32(s, "id", id) || !get_u32(s, "channelId", channel)) {
        return invalid(
            "subscribe: each subscription needs unsigned 32-bit \"id\" and \"channelId\"");
      }
      r.subscriptions.emplace_back(id, channel);
    }
    r.kind = ClientRequest::Kind::kSubscribe;
    return r;
  }
  if (name == "unsubscribe") {
    const auto ids = j.find("subscriptionIds");
    if (ids == j.end() || !ids->is_array()) {
      return invalid("unsubscribe: no \"subscriptionIds\" array");
    }
    for (const json& s : *ids) {
      if (!s.is_number_unsigned() || s.get<std::uint64_t>() > 0xffffffffu) {
        return invalid("unsubscribe: subscription ids are unsigned 32-bit numbers");
      }
      r.unsubscriptions.push_back(static_cast<std::uint32_t>(s.get<std::uint64_t>()));
    }
    r.kind = ClientRequest::Kind::kUnsubscribe;
    return r;
  }
  return invalid("operation \"" + name +
                 "\" is not offered (this server takes subscribe and unsubscribe)");
}

}  // namespace taut::foxglove
