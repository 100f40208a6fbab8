#pragma once
// DDS Security material for a Taut system: a certificate authority, one identity per role (each
// component, the recorder, read-only monitors, the mission sender), a governance document and one
// permissions document per identity, all signed by the CA as S/MIME, as the OMG DDS Security
// builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) read them. Pure: std and OpenSSL,
// no DDS; the DDS layer hands the files to Fast DDS (common/dds/participant.cpp).
//
// A security directory DIR holds:
//   DIR/ca.cert.pem                 the CA certificate (identity CA and permissions CA)
//   DIR/private/ca.key.pem          the CA's private key (mode 0600; keep it off the vehicle)
//   DIR/governance.xml              the domain rules, and DIR/governance.p7s, signed
//   DIR/ROLE/cert.pem, key.pem      the role's identity (key mode 0600)
//   DIR/ROLE/permissions.xml        what the role may publish and subscribe, and
//   DIR/ROLE/permissions.p7s        the same, signed
// The signed .p7s files are what Fast DDS reads; the .xml files are their readable copies.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace taut::security {

// Every message names the file (and what was expected), e.g.
// "DIR/planner/cert.pem: certificate expired on 2026-12-01 10:00:00 UTC".
class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Who may do what: DDS topic names (as in common/dds/topics.hpp).
struct Role {
  std::string name;                     // "planner": the directory and the certificate's CN
  std::string summary;                  // one line, for `taut security check`
  std::vector<std::string> publishes;   // topics it may write
  std::vector<std::string> subscribes;  // topics it may read
};

// vehicle, sonar, modeller, planner, autopilot (the five components, each writing Health too),
// recorder (reads everything), monitor (reads everything, writes nothing), mission (writes
// MissionGoal, reads Health).
const std::vector<Role>& roles();
// The role by name, or nullptr.
const Role* find_role(std::string_view name);
// The role of a binary: "taut-planner" -> planner; nullptr for a name that is no role.
const Role* role_of_binary(std::string_view binary);

struct Validity {
  int days = 365;            // each certificate and grant is valid this long
  std::int64_t start_s = 0;  // from now plus this [s] (tests issue expired ones with < 0)
};

// Creates DIR (and its parents) with a new CA, every role's identity and permissions, and the
// governance. Refuses (SecurityError naming it) a DIR that already holds a CA.
void init(const std::string& dir, const Validity& validity);

// Issues one role anew with DIR's CA (a new key, certificate and permissions): rotation of one
// identity, or replacing one that expires. The other roles are untouched.
void issue(const std::string& dir, std::string_view role, const Validity& validity);

// The files one participant hands to Fast DDS: plain paths under DIR (Fast DDS's properties
// take them with a "file://" prefix).
struct IdentityFiles {
  std::string ca_cert;  // identity CA and permissions CA
  std::string cert;
  std::string key;
  std::string governance;   // the signed .p7s
  std::string permissions;  // the signed .p7s
};
IdentityFiles identity_files(const std::string& dir, std::string_view role);

// What a participant checks before it joins the domain, so that a bad file is named instead of
// Fast DDS failing to create the participant: every file exists and is readable; the
// certificate is signed by the CA and valid now; the governance and the permissions are signed
// by the CA, unaltered, and the permissions grant the certificate's subject and are valid now.
// Throws SecurityError naming the file and what is wrong.
IdentityFiles check_identity(const std::string& dir, std::string_view role);
// The same for several roles (the CA and the governance read once), as a launcher checks every
// identity it hands out before it starts anything; throws on the first failure.
void check_identities(const std::string& dir, const std::vector<std::string>& roles);

// `taut security check DIR`: every role checked as above, and who may do what. `ok` is false
// when any role fails; the text names each failure.
struct CheckReport {
  bool ok = true;
  std::string text;
};
CheckReport check_all(const std::string& dir);

}  // namespace taut::security
