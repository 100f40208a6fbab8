#pragma once
// Who may use the server (server.hpp): the checks on a request's Host, Origin, subprotocol and
// token, apart from the I/O so that each is tested alone. Pure: no I/O but make_token()'s
// random device.

#include <cstdint>
#include <string>
#include <string_view>

namespace taut::foxglove {

// Whether a Sec-WebSocket-Protocol header offers foxglove.websocket.v1 among its tokens.
bool offers_subprotocol(std::string_view header);

// Whether the Host header names this server by an address, not by a DNS name: a page of
// another site can point its own name at this machine (DNS rebinding) and then be "same
// origin" with it, but it cannot make the browser send an IP literal or localhost as its Host.
// An IP literal (IPv4, or IPv6 in brackets) or localhost, with this server's port or none.
bool host_allowed(std::string_view host, std::uint16_t port);

// Whether a browser page at `origin` may open the WebSocket: none given (Foxglove's desktop
// app, Node, tools), this server's own page (the same host and port as the Host header,
// which host_allowed() has checked, over http or https), or Foxglove's web app over https.
// Any other site's page in the operator's browser is refused, so it cannot read the mission;
// so are a sandboxed or opaque origin ("null") and local files ("file://"), which any page
// can produce.
bool origin_allowed(std::string_view origin, std::string_view host);

// Whether a request presents `token`: as the query parameter token=T of its target, as the
// cookie taut_token=T (which the server sets on the page it serves for a right ?token=), or
// as "Authorization: Bearer T". Compared in time independent of where they differ.
bool token_presented(std::string_view target, std::string_view cookie,
                     std::string_view authorization, std::string_view token);

// 128 random bits from the system's random device, as 32 lowercase hex digits.
std::string make_token();

// Whether an address to listen on reaches only this machine (127.0.0.0/8, ::1, localhost).
bool is_loopback(std::string_view address);

}  // namespace taut::foxglove
