#pragma once
// The service manager's readiness protocol (sd_notify(3)): a datagram such as "READY=1" to the
// socket in $NOTIFY_SOCKET, which systemd sets for Type=notify services. No libsystemd: the
// protocol is one sendto().

#include <string>

namespace taut::launch {

// True when $NOTIFY_SOCKET names a socket (a path, or @ for an abstract one).
bool service_manager_listening();
// Sends `state` (e.g. "READY=1\nSTATUS=5 components up"); false if there is no socket or the
// send failed.
bool notify_service_manager(const std::string& state);

}  // namespace taut::launch
