#pragma once
// Raw TCP to a server on 127.0.0.1 for tests that must send what no well-behaved client would
// (a request cut short, a body announced and never sent, garbage).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace taut::test {

// A socket connected to 127.0.0.1:port, or -1.
inline int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline bool send_all(int fd, const std::string& data) {
  return ::send(fd, data.data(), data.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(data.size());
}

// Everything the peer sends until it closes (or an error).
inline std::string read_to_end(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

// One request to 127.0.0.1:port as written; the whole response ("" when it could not connect).
inline std::string http(int port, const std::string& request) {
  const int fd = connect_loopback(port);
  if (fd < 0) return "";
  std::string out;
  if (send_all(fd, request)) out = read_to_end(fd);
  ::close(fd);
  return out;
}

}  // namespace taut::test
