#include "common/security/security.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>

#include "common/security/documents.hpp"
#include "common/security/openssl.hpp"

namespace taut::security {
namespace {
namespace fs = std::filesystem;
using detail::CertPtr;
using detail::KeyPtr;

// The topic names of common/dds/topics.hpp (this library links no DDS; the unit tests check
// that every name here is one of that header's).
constexpr const char* kVehicleState = "taut/vehicle_state";
constexpr const char* kSonarImage = "taut/sonar_image";
constexpr const char* kObstacleMap = "taut/obstacle_map";
constexpr const char* kPlannedPath = "taut/planned_path";
constexpr const char* kActuatorCommand = "taut/actuator_command";
constexpr const char* kMissionGoal = "taut/mission_goal";
constexpr const char* kHealth = "taut/health";
constexpr const char* kContacts = "taut/contacts";

constexpr const char* kCaName = "Taut CA";
constexpr int kMaxDays = 3650;
// Fast DDS 2.9 reads a grant's <validity> with std::mktime, as local time, while the
// certificate's validity is UTC. The grant is therefore 14 h (the widest UTC offset) wider on
// each side than the certificate it names, so that in any time zone the certificate, checked
// in UTC by the PKI-DH plugin, is what bounds the identity.
constexpr std::time_t kZoneMargin_s = 14 * 3600;

struct Files {
  explicit Files(const std::string& d)
      : dir(d),
        ca_cert(join("ca.cert.pem")),
        ca_key(join("private/ca.key.pem")),
        governance_xml(join("governance.xml")),
        governance_p7s(join("governance.p7s")) {}
  std::string join(const std::string& rel) const { return (fs::path(dir) / rel).string(); }
  std::string role_file(std::string_view role, const char* name) const {
    return (fs::path(dir) / std::string(role) / name).string();
  }
  std::string dir, ca_cert, ca_key, governance_xml, governance_p7s;
};

std::string utc_text(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

std::string join_list(const std::vector<std::string>& items, const char* empty) {
  if (items.empty()) return empty;
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// Writes through a temporary beside the file and renames it over, so a reader sees the old
// file or the new one; the mode is set before any byte is written (keys are never readable by
// others, not even for a moment).
void write_file(const std::string& path, const std::string& content, mode_t mode) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (fd < 0) throw SecurityError(path + ": cannot be written: " + std::strerror(errno));
  bool ok = ::fchmod(fd, mode) == 0;
  std::size_t done = 0;
  while (ok && done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  const int saved = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(ok ? errno : saved);
    ::unlink(tmp.c_str());
    throw SecurityError(path + ": cannot be written: " + why);
  }
}

void make_dir(const std::string& path, fs::perms perms) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (!ec) fs::permissions(path, perms, ec);
  if (ec) throw SecurityError(path + ": cannot create the directory: " + ec.message());
}

const Role& need_role(std::string_view name) {
  if (const Role* r = find_role(name)) return *r;
  std::string names;
  for (const auto& r : roles()) names += (names.empty() ? "" : ", ") + r.name;
  throw SecurityError("unknown role '" + std::string(name) + "' (expected one of " + names + ")");
}

struct Window {
  std::time_t not_before, not_after;
};
Window window_of(const Validity& v) {
  if (v.days < 1 || v.days > kMaxDays) {
    throw SecurityError("validity of " + std::to_string(v.days) + " days: expected 1 to " +
                        std::to_string(kMaxDays));
  }
  const std::time_t from = std::time(nullptr) + static_cast<std::time_t>(v.start_s);
  return {from, from + static_cast<std::time_t>(v.days) * 86400};
}

void issue_role(const Files& f, const Role& role, X509* ca, EVP_PKEY* ca_key, const Window& w) {
  make_dir(f.join(role.name), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  KeyPtr key = detail::generate_key();
  CertPtr cert = detail::make_certificate({role.name, false, w.not_before, w.not_after}, key.get(),
                                          ca, ca_key);
  documents::Grant grant;
  grant.name = "taut-" + role.name;
  grant.subject_name = detail::subject_rfc2253(cert.get());
  grant.not_before = w.not_before - kZoneMargin_s;
  grant.not_after = w.not_after + kZoneMargin_s;
  grant.publishes = role.publishes;
  grant.subscribes = role.subscribes;
  const std::string permissions = documents::permissions_xml(grant);

  write_file(f.role_file(role.name, "key.pem"), detail::key_pem(key.get()), 0600);
  write_file(f.role_file(role.name, "cert.pem"), detail::cert_pem(cert.get()), 0644);
  write_file(f.role_file(role.name, "permissions.xml"), permissions, 0644);
  write_file(f.role_file(role.name, "permissions.p7s"), detail::smime_sign(permissions, ca, ca_key),
             0644);
}

// --- checks -------------------------------------------------------------------------------

struct StoreFree {
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
};

CertPtr check_ca(const Files& f) {
  CertPtr ca = detail::load_certificate(f.ca_cert);
  if (X509_check_ca(ca.get()) == 0) throw SecurityError(f.ca_cert + ": not a CA certificate");
  if (X509_verify(ca.get(), X509_get0_pubkey(ca.get())) != 1) {
    detail::openssl_errors();
    throw SecurityError(f.ca_cert + ": not self-signed");
  }
  const std::time_t now = std::time(nullptr);
  if (now < detail::not_before(ca.get())) {
    throw SecurityError(f.ca_cert + ": certificate not valid until " +
                        utc_text(detail::not_before(ca.get())));
  }
  if (now > detail::not_after(ca.get())) {
    throw SecurityError(f.ca_cert + ": certificate expired on " +
                        utc_text(detail::not_after(ca.get())));
  }
  return ca;
}

// X509_verify_cert against a store holding only the CA, at the current time.
void check_certificate(X509* cert, const std::string& path, X509* ca, const std::string& ca_path) {
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  std::unique_ptr<X509_STORE_CTX, StoreFree> ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca) != 1 ||
      X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) {
    throw SecurityError(path + ": cannot be verified (OpenSSL: " + detail::openssl_errors() + ")");
  }
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int err = X509_STORE_CTX_get_error(ctx.get());
  X509* bad = X509_STORE_CTX_get_current_cert(ctx.get());
  const bool leaf = X509_STORE_CTX_get_error_depth(ctx.get()) == 0;
  const std::string& which = leaf ? path : ca_path;
  detail::openssl_errors();
  switch (err) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      throw SecurityError(which + ": certificate expired on " +
                          utc_text(detail::not_after(bad != nullptr ? bad : cert)));
    case X509_V_ERR_CERT_NOT_YET_VALID:
      throw SecurityError(which + ": certificate not valid until " +
                          utc_text(detail::not_before(bad != nullptr ? bad : cert)));
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE:
    case X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT:
    case X509_V_ERR_SELF_SIGNED_CERT_IN_CHAIN:
      throw SecurityError(path + ": not issued by " + ca_path + " (signed by another CA)");
    default:
      throw SecurityError(which + ": does not verify against " + ca_path + ": " +
                          X509_verify_cert_error_string(err));
  }
}

// The readable copy beside a signed document (permissions.xml beside permissions.p7s) must say
// what is signed: only the signed one is used, so an edited copy would mislead its reader.
// (`taut security check` only: a component starts on the signed document alone.)
void check_readable_copy(const std::string& xml, const std::string& p7s,
                         const std::string& signed_content, const std::string& fix) {
  struct stat st {};
  if (::stat(xml.c_str(), &st) != 0) return;  // none beside it: nothing to mislead
  // S/MIME signs text in canonical form (CRLF line ends): compared without the CRs.
  auto text = [](std::string t) {
    std::erase(t, '\r');
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    return t;
  };
  if (text(detail::read_file(xml)) != text(signed_content)) {
    throw SecurityError(xml + ": differs from what " + p7s +
                        " signs; only the signed document is used, so edits here take no effect "
                        "(" +
                        fix + ")");
  }
}

void check_governance(const Files& f, X509* ca) {
  const std::string content =
      detail::smime_verify(detail::read_file(f.governance_p7s), f.governance_p7s, ca, f.ca_cert);

  try {
    documents::read_governance(content);
  } catch (const std::exception& e) {
    throw SecurityError(f.governance_p7s +
                        ": the signed content is not a governance document: " + e.what());
  }
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

struct Checked {
  IdentityFiles files;
  std::string subject;
  std::time_t cert_not_after = 0;
  documents::Grant grant;
};

Checked check_role(const Files& f, const Role& role, X509* ca, bool with_governance) {
  Checked out;
  out.files = identity_files(f.dir, role.name);
  const IdentityFiles& id = out.files;

  CertPtr cert = detail::load_certificate(id.cert);
  check_certificate(cert.get(), id.cert, ca, id.ca_cert);
  // The identity is this role's, not another's copied here (same permissions or not).
  const std::string expected = "CN=" + role.name + ",O=Taut";
  if (const std::string s = detail::subject_rfc2253(cert.get()); s != expected) {
    throw SecurityError(id.cert + ": the certificate of '" + s + "', not of the role " + role.name +
                        " ('" + expected + "')");
  }
  // Like ssh with its keys: a private key others can read is refused, not used.
  struct stat st {};
  if (::stat(id.key.c_str(), &st) == 0 && (st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw SecurityError(id.key + ": readable by other users (mode " + mode +
                        "): expected mode 0600 (chmod 600 " + id.key + ")");
  }
  KeyPtr key = detail::load_key(id.key);
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    detail::openssl_errors();
    throw SecurityError(id.key + ": does not match " + id.cert + " (the key of another identity?)");
  }
  if (with_governance) check_governance(f, ca);

  const std::string content =
      detail::smime_verify(detail::read_file(id.permissions), id.permissions, ca, id.ca_cert);
  try {
    out.grant = documents::read_permissions(content);
  } catch (const std::exception& e) {
    throw SecurityError(id.permissions +
                        ": the signed content is not a Taut permissions document: " + e.what());
  }
  out.subject = detail::subject_rfc2253(cert.get());
  out.cert_not_after = detail::not_after(cert.get());
  const documents::Grant& g = out.grant;
  if (g.subject_name != out.subject) {
    throw SecurityError(id.permissions + ": grants '" + g.subject_name + "', but " + id.cert +
                        " is '" + out.subject + "'");
  }
  const std::time_t now = std::time(nullptr);
  if (now < g.not_before) {
    throw SecurityError(id.permissions + ": grant not valid until " + utc_text(g.not_before));
  }
  if (now > g.not_after) {
    throw SecurityError(id.permissions + ": grant expired on " + utc_text(g.not_after));
  }
  if (sorted(g.publishes) != sorted(role.publishes) ||
      sorted(g.subscribes) != sorted(role.subscribes)) {
    throw SecurityError(id.permissions + ": grants publishing " +
                        join_list(g.publishes, "nothing") + " and subscribing " +
                        join_list(g.subscribes, "nothing") + ", but the role " + role.name +
                        " publishes " + join_list(role.publishes, "nothing") + " and subscribes " +
                        join_list(role.subscribes, "nothing") + " (issue it anew)");
  }
  return out;
}

}  // namespace

const std::vector<Role>& roles() {
  static const std::vector<Role> table = {
      {"vehicle",
       "the vehicle (or its simulation): writes its state (and, simulated, the world's "
       "contacts), follows actuator commands",
       {kVehicleState, kHealth, kContacts},
       {kActuatorCommand, kMissionGoal}},
      {"sonar", "the sonar emulator: writes sonar images", {kSonarImage, kHealth}, {kVehicleState}},
      {"modeller",
       "the obstacle modeller: sonar images to an obstacle map",
       {kObstacleMap, kHealth},
       {kSonarImage, kVehicleState, kMissionGoal, kContacts}},
      {"planner",
       "the path planner: obstacle map and goal to a planned path",
       {kPlannedPath, kHealth},
       {kObstacleMap, kVehicleState, kMissionGoal, kContacts}},
      {"autopilot",
       "the autopilot: planned path to actuator commands",
       {kActuatorCommand, kHealth},
       {kPlannedPath, kVehicleState, kMissionGoal}},
      {"recorder",
       "the recorder: reads every topic",
       {},
       {kVehicleState, kSonarImage, kObstacleMap, kPlannedPath, kActuatorCommand, kMissionGoal,
        kHealth, kContacts}},
      {"monitor",
       "read-only monitoring tools: read every topic, write nothing",
       {},
       {kVehicleState, kSonarImage, kObstacleMap, kPlannedPath, kActuatorCommand, kMissionGoal,
        kHealth, kContacts}},
      {"mission", "the mission sender: writes the MissionGoal, reads nothing", {kMissionGoal}, {}},
      {"contacts",
       "a contact source (an AIS receiver, `taut contact`): writes contacts, reads nothing",
       {kContacts},
       {}},
  };
  return table;
}

const Role* find_role(std::string_view name) {
  for (const auto& r : roles()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

const Role* role_of_binary(std::string_view binary) {
  if (const auto slash = binary.rfind('/'); slash != std::string_view::npos) {
    binary.remove_prefix(slash + 1);
  }
  constexpr std::string_view kPrefix = "taut-";
  if (binary.substr(0, kPrefix.size()) == kPrefix) binary.remove_prefix(kPrefix.size());
  return find_role(binary);
}

void init(const std::string& dir, const Validity& validity) {
  const Window w = window_of(validity);
  const Files f(dir);
  for (const auto* path : {&f.ca_cert, &f.ca_key}) {
    std::error_code ec;
    if (fs::exists(*path, ec) || ec) {
      throw SecurityError(*path +
                          ": already exists: init makes a new CA only where there is none "
                          "(issue renews one role with the existing CA)");
    }
  }
  make_dir(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                    fs::perms::others_read | fs::perms::others_exec);
  make_dir(f.join("private"), fs::perms::owner_all);

  KeyPtr ca_key = detail::generate_key();
  CertPtr ca = detail::make_certificate({kCaName, true, w.not_before, w.not_after}, ca_key.get(),
                                        nullptr, nullptr);
  write_file(f.ca_key, detail::key_pem(ca_key.get()), 0600);
  write_file(f.ca_cert, detail::cert_pem(ca.get()), 0644);

  const std::string governance = documents::governance_xml();
  write_file(f.governance_xml, governance, 0644);
  write_file(f.governance_p7s, detail::smime_sign(governance, ca.get(), ca_key.get()), 0644);

  for (const auto& role : roles()) issue_role(f, role, ca.get(), ca_key.get(), w);
}

void issue(const std::string& dir, std::string_view role, const Validity& validity) {
  const Role& r = need_role(role);
  const Window w = window_of(validity);
  const Files f(dir);
  CertPtr ca = detail::load_certificate(f.ca_cert);
  KeyPtr ca_key = detail::load_key(f.ca_key);
  if (X509_check_private_key(ca.get(), ca_key.get()) != 1) {
    detail::openssl_errors();
    throw SecurityError(f.ca_key + ": does not match " + f.ca_cert);
  }
  // An identity cannot outlive its CA: Fast DDS refuses it once the CA has expired.
  if (const std::time_t ca_end = detail::not_after(ca.get()); w.not_after > ca_end) {
    throw SecurityError(f.role_file(r.name, "cert.pem") + ": " + std::to_string(validity.days) +
                        " days would end on " + utc_text(w.not_after) + ", after the CA " +
                        f.ca_cert + " expires on " + utc_text(ca_end) +
                        ": issue it for fewer days, or init a new CA");
  }
  issue_role(f, r, ca.get(), ca_key.get(), w);
}

IdentityFiles identity_files(const std::string& dir, std::string_view role) {
  const Role& r = need_role(role);
  const Files f(dir);
  return {f.ca_cert, f.role_file(r.name, "cert.pem"), f.role_file(r.name, "key.pem"),
          f.governance_p7s, f.role_file(r.name, "permissions.p7s")};
}

IdentityFiles check_identity(const std::string& dir, std::string_view role) {
  const Role& r = need_role(role);
  const Files f(dir);
  CertPtr ca = check_ca(f);
  return check_role(f, r, ca.get(), true).files;
}

void check_identities(const std::string& dir, const std::vector<std::string>& roles) {
  const Files f(dir);
  CertPtr ca = check_ca(f);
  check_governance(f, ca.get());
  for (const auto& role : roles) check_role(f, need_role(role), ca.get(), false);
}

CheckReport check_all(const std::string& dir) {
  CheckReport report;
  const Files f(dir);
  char line[160];
  const auto add = [&](bool ok, const std::string& what, const std::string& text) {
    std::snprintf(line, sizeof line, "%-4s  %-10s  ", ok ? "ok" : "FAIL", what.c_str());
    report.text += line + text + "\n";
    report.ok = report.ok && ok;
  };
  CertPtr ca;
  try {
    ca = check_ca(f);
    add(true, "ca",
        f.ca_cert + "  " + detail::subject_rfc2253(ca.get()) + ", valid until " +
            utc_text(detail::not_after(ca.get())));
  } catch (const SecurityError& e) {
    add(false, "ca", e.what());
    return report;
  }
  try {
    check_governance(f, ca.get());
    check_readable_copy(f.governance_xml, f.governance_p7s,
                        detail::smime_verify(detail::read_file(f.governance_p7s), f.governance_p7s,
                                             ca.get(), f.ca_cert),
                        "init a new directory to change the rules");
    add(true, "governance",
        f.governance_p7s + "  signed by the CA (its rules, readable: " + f.governance_xml + ")");
  } catch (const SecurityError& e) {
    add(false, "governance", e.what());
  }
  for (const auto& role : roles()) {
    try {
      const Checked c = check_role(f, role, ca.get(), false);
      check_readable_copy(f.role_file(role.name, "permissions.xml"), c.files.permissions,
                          detail::smime_verify(detail::read_file(c.files.permissions),
                                               c.files.permissions, ca.get(), f.ca_cert),
                          "taut security issue " + f.dir + " " + role.name + " writes both anew");
      add(true, role.name,
          c.subject + ", valid until " + utc_text(c.cert_not_after) +
              "  publishes: " + join_list(c.grant.publishes, "nothing") +
              "; subscribes: " + join_list(c.grant.subscribes, "nothing"));
    } catch (const SecurityError& e) {
      add(false, role.name, e.what());
    }
  }
  return report;
}

}  // namespace taut::security
