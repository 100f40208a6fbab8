#pragma once
// The governance and permissions documents of the OMG DDS Security 1.1 builtin
// Access-Permissions plugin, in the element order Fast DDS 2.9's parsers require
// (src/cpp/security/accesscontrol/GovernanceParser.cpp and PermissionsParser.cpp read each
// element in a fixed sequence, and a comment after <domain_access_rules> is refused: the
// documents carry none).

#include <ctime>
#include <string>
#include <vector>

namespace taut::security::documents {

inline constexpr int kFirstDomain = 0;
inline constexpr int kLastDomain = 232;  // the highest domain id Fast DDS maps to ports

// One domain rule for domains 0-232: authenticated participants only, join access control,
// discovery and liveliness encrypted, RTPS messages not (the submessages are); every topic
// ("*"): read and write access control, metadata signed, data encrypted.
std::string governance_xml();

struct Grant {
  std::string name;          // <grant name="...">
  std::string subject_name;  // RFC 2253, as the certificate's subject prints
  std::time_t not_before = 0, not_after = 0;
  std::vector<std::string> publishes, subscribes;
  bool default_deny = true;
};

// One grant: the role's topics in one allow rule for domains 0-232, DENY otherwise.
std::string permissions_xml(const Grant& grant);

// Reads what permissions_xml writes (the signed content of a permissions.p7s); throws
// std::runtime_error saying what is missing.
Grant read_permissions(const std::string& text);
// Checks that the text is a governance document with at least one domain rule.
void read_governance(const std::string& text);

// "YYYY-MM-DDTHH:MM:SS", UTC, as the permissions' <validity> holds it.
std::string iso_utc(std::time_t t);
// Reads the form above as UTC; false when it is not that form.
bool parse_iso_utc(const std::string& text, std::time_t& t);

}  // namespace taut::security::documents
