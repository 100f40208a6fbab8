// taut security init|issue|check: the DDS Security material of a Taut system (a CA, one
// identity and signed permissions per role, the signed governance), made and checked by
// common/security.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "common/security/security.hpp"
#include "tool_support.hpp"

namespace taut::cli {
namespace {

constexpr const char* kUsage = R"(usage: taut security SUBCOMMAND [options]
  taut security init DIR       a new CA, every role's identity and permissions, the governance
  taut security issue DIR ROLE a new key, certificate and permissions for one role (rotation)
  taut security check DIR      check every file as a participant would before joining
Each takes --help.
)";

std::string role_list() {
  std::string names;
  for (const auto& r : security::roles()) names += (names.empty() ? "" : ", ") + r.name;
  return names;
}

void add_days(util::Args& a) {
  a.integer("days", "N", "certificates and grants valid for N days from now", "365", 1, 3650);
}

security::Validity validity_of(const util::Args& a) {
  security::Validity v;
  v.days = static_cast<int>(a.get_int("days"));  // in range: the parser checked it
  return v;
}

int init(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("DIR", "the security directory to create (refused if it holds a CA)");
  add_days(a);
  if (int rc = parse_or_exit(a, args, "taut security init DIR [--days N]",
                             "Creates a certificate authority, one identity (key, certificate, "
                             "signed permissions) for each role and the signed governance.",
                             false);
      rc >= 0) {
    return rc;
  }
  const std::string dir = a.positionals()[0];
  try {
    security::init(dir, validity_of(a));
  } catch (const security::SecurityError& e) {
    std::fprintf(stderr, "taut security init: %s\n", e.what());
    return 1;
  }
  std::printf("%s: the CA (ca.cert.pem, private/ca.key.pem), governance.xml and .p7s\n",
              dir.c_str());
  for (const auto& r : security::roles()) {
    std::printf("  %-10s %s/%s/{cert.pem, key.pem, permissions.xml, permissions.p7s}\n",
                r.name.c_str(), dir.c_str(), r.name.c_str());
  }
  std::printf(
      "valid for %ld days. %s/private holds the CA's key: keep it on this machine, never copy it "
      "to the vehicle (a machine needs ca.cert.pem, governance.p7s and its roles' folders).\n",
      a.get_int("days"), dir.c_str());
  return 0;
}

int issue(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("DIR", "the security directory (its CA signs the new identity)");
  a.positional("ROLE", "one of " + role_list());
  add_days(a);
  if (int rc = parse_or_exit(a, args, "taut security issue DIR ROLE [--days N]",
                             "Issues one role anew with DIR's CA: a new key, certificate and "
                             "signed permissions. The other roles are untouched.",
                             false);
      rc >= 0) {
    return rc;
  }
  const std::string dir = a.positionals()[0], role = a.positionals()[1];
  if (security::find_role(role) == nullptr) {
    std::fprintf(stderr, "taut security issue: ROLE: expected one of %s, got '%s'\n",
                 role_list().c_str(), role.c_str());
    return 2;
  }
  try {
    security::issue(dir, role, validity_of(a));
  } catch (const security::SecurityError& e) {
    std::fprintf(stderr, "taut security issue: %s\n", e.what());
    return 1;
  }
  const auto files = security::identity_files(dir, role);
  std::printf("%s: issued %s, %s and %s, valid for %ld days\n", role.c_str(), files.cert.c_str(),
              files.key.c_str(), files.permissions.c_str(), a.get_int("days"));
  return 0;
}

int check(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("DIR", "the security directory");
  if (int rc = parse_or_exit(a, args, "taut security check DIR",
                             "Checks the CA, the governance and every role's certificate, key and "
                             "permissions, and says who may publish and subscribe what. Exit 0 "
                             "when all are good, 1 when any is not.",
                             false);
      rc >= 0) {
    return rc;
  }
  const security::CheckReport report = security::check_all(a.positionals()[0]);
  std::fputs(report.text.c_str(), stdout);
  return report.ok ? 0 : 1;
}

}  // namespace

int security(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "init") return init(rest);
  if (args[0] == "issue") return issue(rest);
  if (args[0] == "check") return check(rest);
  std::fprintf(stderr, "taut security: unknown subcommand '%s' (expected init, issue or check)\n",
               args[0].c_str());
  return 2;
}

}  // namespace taut::cli
