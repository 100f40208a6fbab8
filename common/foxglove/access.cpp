#include "common/foxglove/access.hpp"

#include <boost/asio/ip/address.hpp>
#include <random>

#include "common/foxglove/protocol.hpp"

namespace taut::foxglove {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// Calls f(item) for each item of a list separated by `sep`; stops when f returns true.
template <class F>
bool any_of_list(std::string_view list, char sep, F f) {
  std::size_t pos = 0;
  while (pos <= list.size()) {
    std::size_t end = list.find(sep, pos);
    if (end == std::string_view::npos) end = list.size();
    if (f(trimmed(list.substr(pos, end - pos)))) return true;
    pos = end + 1;
  }
  return false;
}

bool same_secret(std::string_view given, std::string_view token) {
  if (given.size() != token.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(given[i] ^ token[i]);
  return diff == 0;
}

}  // namespace

bool offers_subprotocol(std::string_view header) {
  return any_of_list(header, ',', [](std::string_view t) { return t == kSubprotocol; });
}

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

bool token_presented(std::string_view target, std::string_view cookie,
                     std::string_view authorization, std::string_view token) {
  if (token.empty()) return true;
  auto value_is_token = [&](std::string_view item, std::string_view key) {
    return item.starts_with(key) && same_secret(item.substr(key.size()), token);
  };
  if (const auto q = target.find('?'); q != std::string_view::npos) {
    std::string_view query = target.substr(q + 1);
    query = query.substr(0, query.find('#'));
    if (any_of_list(query, '&', [&](std::string_view p) { return value_is_token(p, "token="); }))
      return true;
  }
  if (any_of_list(cookie, ';',
                  [&](std::string_view c) { return value_is_token(c, "taut_token="); }))
    return true;
  return value_is_token(trimmed(authorization), "Bearer ");
}

std::string make_token() {
  std::random_device device;  // /dev/urandom on Linux
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t word = device();
    for (int b = 0; b < 8; ++b) out += kHex[(word >> (4 * b)) & 0xf];
  }
  return out;
}

bool is_loopback(std::string_view address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(std::string(address), ec);
  return !ec && a.is_loopback();
}

}  // namespace taut::foxglove
