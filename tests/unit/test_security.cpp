// The security material: a CA, one identity and signed permissions per role, the signed
// governance, and the checks that name a bad file before Fast DDS would refuse it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "common/dds/topics.hpp"
#include "common/security/documents.hpp"
#include "common/security/openssl.hpp"
#include "common/security/security.hpp"

namespace taut::security {
namespace {
namespace fs = std::filesystem;

constexpr std::int64_t kDay_s = 86400;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spill(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// The message of the SecurityError that `f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SecurityError& e) {
    return e.what();
  }
  return "";
}

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("taut-security-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(root_);
    dir_ = (root_ / "sec").string();
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string file(const std::string& rel) const { return (fs::path(dir_) / rel).string(); }

  fs::path root_;
  std::string dir_;
};

TEST(SecurityRoles, RoleOfBinaryStripsTheTautPrefix) {
  ASSERT_NE(role_of_binary("taut-planner"), nullptr);
  EXPECT_EQ(role_of_binary("taut-planner")->name, "planner");
  EXPECT_EQ(role_of_binary("taut-sonar")->name, "sonar");
  EXPECT_EQ(role_of_binary("/usr/bin/taut-vehicle")->name, "vehicle");
  EXPECT_EQ(role_of_binary("monitor")->name, "monitor");
  EXPECT_EQ(role_of_binary("taut-goal"), nullptr);
  EXPECT_EQ(role_of_binary("taut"), nullptr);
  EXPECT_EQ(role_of_binary(""), nullptr);
  EXPECT_EQ(find_role("nobody"), nullptr);
}

TEST(SecurityRoles, EveryTopicIsOneOfTheDataModel) {
  for (const auto& r : roles()) {
    for (const auto* list : {&r.publishes, &r.subscribes}) {
      for (const auto& t : *list) {
        EXPECT_NE(dds::find_topic(t), nullptr) << r.name << ": " << t;
      }
    }
  }
}

TEST(SecurityRoles, EachTopicHasExactlyTheExpectedWriters) {
  std::map<std::string, std::set<std::string>> writers;
  for (const auto& r : roles()) {
    for (const auto& t : r.publishes) writers[t].insert(r.name);
  }
  using S = std::set<std::string>;
  EXPECT_EQ(writers["taut/vehicle_state"], S{"vehicle"});
  EXPECT_EQ(writers["taut/sonar_image"], S{"sonar"});
  EXPECT_EQ(writers["taut/obstacle_map"], S{"modeller"});
  EXPECT_EQ(writers["taut/planned_path"], S{"planner"});
  EXPECT_EQ(writers["taut/actuator_command"], S{"autopilot"});
  EXPECT_EQ(writers["taut/mission_goal"], S{"mission"});
  EXPECT_EQ(writers["taut/health"], (S{"vehicle", "sonar", "modeller", "planner", "autopilot"}));
  EXPECT_EQ(writers["taut/contacts"], (S{"vehicle", "contacts"}));
}

TEST_F(Security, InitThenEveryRoleChecksOk) {
  init(dir_, Validity{});
  const CheckReport report = check_all(dir_);
  EXPECT_TRUE(report.ok) << report.text;
  for (const auto& r : roles()) {
    EXPECT_NE(report.text.find("ok    " + r.name), std::string::npos) << report.text;
    const IdentityFiles f = check_identity(dir_, r.name);
    EXPECT_EQ(f.cert, file(r.name + "/cert.pem"));
    EXPECT_EQ(f.permissions, file(r.name + "/permissions.p7s"));
    EXPECT_EQ(f.governance, file("governance.p7s"));
    EXPECT_EQ(f.ca_cert, file("ca.cert.pem"));
  }
  EXPECT_NE(report.text.find("CN=planner,O=Taut"), std::string::npos) << report.text;
}

TEST_F(Security, KeysArePrivate) {
  init(dir_, Validity{});
  EXPECT_EQ(fs::status(file("private")).permissions(), fs::perms::owner_all);
  const auto owner_rw = fs::perms::owner_read | fs::perms::owner_write;
  EXPECT_EQ(fs::status(file("private/ca.key.pem")).permissions(), owner_rw);
  for (const auto& r : roles()) {
    EXPECT_EQ(fs::status(file(r.name + "/key.pem")).permissions(), owner_rw) << r.name;
    EXPECT_NE(slurp(file(r.name + "/key.pem")).find("-----BEGIN PRIVATE KEY-----"),
              std::string::npos)
        << "PKCS#8, unencrypted";
  }
}

TEST_F(Security, InitRefusesADirectoryWithACa) {
  init(dir_, Validity{});
  const std::string before = slurp(file("ca.cert.pem"));
  EXPECT_NE(error_of([&] { init(dir_, Validity{}); }).find(file("ca.cert.pem")), std::string::npos);
  EXPECT_EQ(slurp(file("ca.cert.pem")), before);

  // The key alone is enough to refuse: a CA whose certificate went missing is still a CA.
  fs::remove(file("ca.cert.pem"));
  EXPECT_NE(error_of([&] { init(dir_, Validity{}); }).find(file("private/ca.key.pem")),
            std::string::npos);
}

TEST_F(Security, PermissionsListExactlyTheRolesTopics) {
  init(dir_, Validity{});
  for (const auto& r : roles()) {
    const documents::Grant g =
        documents::read_permissions(slurp(file(r.name + "/permissions.xml")));
    EXPECT_EQ(g.name, "taut-" + r.name);
    EXPECT_EQ(g.subject_name, "CN=" + r.name + ",O=Taut");
    EXPECT_TRUE(g.default_deny);
    EXPECT_EQ(std::set<std::string>(g.publishes.begin(), g.publishes.end()),
              std::set<std::string>(r.publishes.begin(), r.publishes.end()))
        << r.name;
    EXPECT_EQ(std::set<std::string>(g.subscribes.begin(), g.subscribes.end()),
              std::set<std::string>(r.subscribes.begin(), r.subscribes.end()))
        << r.name;
  }
  const auto publishes = [&](const std::string& role) {
    return documents::read_permissions(slurp(file(role + "/permissions.xml"))).publishes;
  };
  const auto has = [](const std::vector<std::string>& v, const std::string& t) {
    return std::find(v.begin(), v.end(), t) != v.end();
  };
  EXPECT_FALSE(has(publishes("planner"), "taut/actuator_command"));
  EXPECT_TRUE(has(publishes("planner"), "taut/planned_path"));
  EXPECT_TRUE(publishes("monitor").empty());
  EXPECT_TRUE(publishes("recorder").empty());
  EXPECT_EQ(slurp(file("monitor/permissions.xml")).find("<publish>"), std::string::npos);
  for (const auto& r : roles()) {
    EXPECT_EQ(has(publishes(r.name), "taut/mission_goal"), r.name == "mission") << r.name;
  }
}

TEST_F(Security, GovernanceSaysWhatIsProtected) {
  init(dir_, Validity{});
  const std::string g = slurp(file("governance.xml"));
  for (const char* expected :
       {"<allow_unauthenticated_participants>false</allow_unauthenticated_participants>",
        "<enable_join_access_control>true</enable_join_access_control>",
        "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>",
        "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>",
        "<rtps_protection_kind>NONE</rtps_protection_kind>",
        "<topic_expression>*</topic_expression>",
        "<enable_read_access_control>true</enable_read_access_control>",
        "<enable_write_access_control>true</enable_write_access_control>",
        "<metadata_protection_kind>NONE</metadata_protection_kind>",
        "<data_protection_kind>ENCRYPT</data_protection_kind>", "<min>0</min>", "<max>232</max>"}) {
    EXPECT_NE(g.find(expected), std::string::npos) << expected;
  }
  EXPECT_EQ(g.find("<!--"), std::string::npos) << "Fast DDS refuses a comment after the rules";
}

TEST_F(Security, ATamperedPermissionsDocumentIsRefused) {
  init(dir_, Validity{});
  const std::string p7s = file("planner/permissions.p7s");
  std::string text = slurp(p7s);
  const auto at = text.find("<topic>taut/planned_path</topic>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<topic>taut/planned_path</topic>").size(),
               "<topic>taut/actuator_command</topic>");
  spill(p7s, text);
  const std::string e = error_of([&] { check_identity(dir_, "planner"); });
  EXPECT_NE(e.find(p7s + ": signature does not verify against " + file("ca.cert.pem")),
            std::string::npos)
      << e;
  const CheckReport report = check_all(dir_);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.text.find("FAIL  planner"), std::string::npos) << report.text;
  EXPECT_NE(report.text.find("ok    autopilot"), std::string::npos) << report.text;
}

TEST_F(Security, ATamperedGovernanceIsRefused) {
  init(dir_, Validity{});
  const std::string p7s = file("governance.p7s");
  std::string text = slurp(p7s);
  const auto at = text.find("<data_protection_kind>ENCRYPT");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<data_protection_kind>ENCRYPT").size(),
               "<data_protection_kind>NONE");
  spill(p7s, text);
  EXPECT_NE(error_of([&] { check_identity(dir_, "sonar"); }).find(p7s + ": signature does not"),
            std::string::npos);
  EXPECT_NE(check_all(dir_).text.find("FAIL  governance"), std::string::npos);
}

// The readable copies beside the signed documents must say what is signed: an edited
// permissions.xml (which nothing uses) is named by `taut security check`; a component still
// starts on the signed document.
TEST_F(Security, AnEditedReadableCopyIsNamedByTheCheck) {
  init(dir_, Validity{});
  EXPECT_TRUE(check_all(dir_).ok) << check_all(dir_).text;
  const std::string xml = file("planner/permissions.xml");
  std::string text = slurp(xml);
  const auto at = text.find("<topic>taut/planned_path</topic>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<topic>taut/planned_path</topic>").size(),
               "<topic>taut/actuator_command</topic>");
  spill(xml, text);
  const CheckReport report = check_all(dir_);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.text.find("FAIL  planner"), std::string::npos) << report.text;
  EXPECT_NE(
      report.text.find(xml + ": differs from what " + file("planner/permissions.p7s") + " signs"),
      std::string::npos)
      << report.text;
  EXPECT_NO_THROW(check_identity(dir_, "planner"));
  spill(file("governance.xml"), "<edited/>");
  EXPECT_NE(check_all(dir_).text.find("FAIL  governance"), std::string::npos);
}

TEST_F(Security, ACertificateOfAnotherCaIsRefused) {
  const std::string other = (root_ / "other").string();
  init(dir_, Validity{});
  init(other, Validity{});
  for (const char* name : {"cert.pem", "key.pem"}) {
    fs::copy_file(fs::path(other) / "planner" / name, file(std::string("planner/") + name),
                  fs::copy_options::overwrite_existing);
  }
  const std::string e = error_of([&] { check_identity(dir_, "planner"); });
  EXPECT_NE(e.find(file("planner/cert.pem") + ": not issued by " + file("ca.cert.pem")),
            std::string::npos)
      << e;

  // Permissions signed by the other CA: the same refusal, naming the permissions.
  fs::copy_file(fs::path(other) / "sonar" / "permissions.p7s", file("sonar/permissions.p7s"),
                fs::copy_options::overwrite_existing);
  EXPECT_NE(error_of([&] {
              check_identity(dir_, "sonar");
            }).find(file("sonar/permissions.p7s") + ": signature does not verify"),
            std::string::npos);
}

TEST_F(Security, AnExpiredCertificateIsRefused) {
  init(dir_, Validity{});
  issue(dir_, "autopilot", Validity{1, -10 * kDay_s});
  const std::string e = error_of([&] { check_identity(dir_, "autopilot"); });
  EXPECT_NE(e.find(file("autopilot/cert.pem") + ": certificate expired on "), std::string::npos)
      << e;
  const CheckReport report = check_all(dir_);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.text.find("FAIL  autopilot"), std::string::npos) << report.text;
}

TEST_F(Security, ACertificateNotYetValidIsRefused) {
  init(dir_, Validity{});
  issue(dir_, "vehicle", Validity{30, 2 * kDay_s});
  const std::string e = error_of([&] { check_identity(dir_, "vehicle"); });
  EXPECT_NE(e.find(file("vehicle/cert.pem") + ": certificate not valid until "), std::string::npos)
      << e;
}

TEST_F(Security, AnExpiredCaIsNamed) {
  init(dir_, Validity{1, -10 * kDay_s});
  const std::string e = error_of([&] { check_identity(dir_, "planner"); });
  EXPECT_NE(e.find(file("ca.cert.pem") + ": certificate expired on "), std::string::npos) << e;
  EXPECT_FALSE(check_all(dir_).ok);
}

TEST_F(Security, AMissingOrForeignKeyIsNamed) {
  init(dir_, Validity{});
  fs::remove(file("modeller/key.pem"));
  const std::string missing = error_of([&] { check_identity(dir_, "modeller"); });
  EXPECT_NE(missing.find(file("modeller/key.pem") + ": cannot be read"), std::string::npos)
      << missing;

  fs::copy_file(file("sonar/key.pem"), file("planner/key.pem"),
                fs::copy_options::overwrite_existing);
  const std::string foreign = error_of([&] { check_identity(dir_, "planner"); });
  EXPECT_NE(foreign.find(file("planner/key.pem") + ": does not match " + file("planner/cert.pem")),
            std::string::npos)
      << foreign;
}

TEST_F(Security, AnIdentityUnderAnotherRolesNameIsRefused) {
  init(dir_, Validity{});
  // sonar's own (valid, CA-signed) certificate and key in planner's place; and the monitor's
  // in the recorder's, whose permissions list the same topics: each is another role's.
  for (const auto& [from, to] : {std::pair{"sonar", "planner"}, std::pair{"monitor", "recorder"}}) {
    for (const char* name : {"cert.pem", "key.pem"}) {
      fs::copy_file(file(std::string(from) + "/" + name), file(std::string(to) + "/" + name),
                    fs::copy_options::overwrite_existing);
    }
    const std::string e = error_of([&] { check_identity(dir_, to); });
    EXPECT_NE(e.find(file(std::string(to) + "/cert.pem") + ": the certificate of 'CN=" + from +
                     ",O=Taut', not of the role " + to),
              std::string::npos)
        << e;
  }
}

TEST_F(Security, AKeyOthersCanReadIsRefused) {
  init(dir_, Validity{});
  fs::permissions(file("planner/key.pem"), fs::perms::owner_read | fs::perms::owner_write |
                                               fs::perms::group_read | fs::perms::others_read);
  const std::string e = error_of([&] { check_identity(dir_, "planner"); });
  EXPECT_NE(e.find(file("planner/key.pem") + ": readable by other users (mode 0644)"),
            std::string::npos)
      << e;
  EXPECT_FALSE(check_all(dir_).ok);
}

TEST_F(Security, AnIdentityCannotOutliveItsCa) {
  init(dir_, Validity{2, 0});
  const std::string before = slurp(file("planner/cert.pem"));
  const std::string e = error_of([&] { issue(dir_, "planner", Validity{365, 0}); });
  EXPECT_NE(e.find(file("planner/cert.pem") + ": 365 days would end on "), std::string::npos) << e;
  EXPECT_NE(e.find("after the CA " + file("ca.cert.pem") + " expires on"), std::string::npos) << e;
  EXPECT_EQ(slurp(file("planner/cert.pem")), before) << "the refused issue changed the identity";
  EXPECT_EQ(error_of([&] { issue(dir_, "planner", Validity{1, 0}); }), "");
}

TEST_F(Security, IssueRotatesOneRoleOnly) {
  init(dir_, Validity{});
  const auto serial = [&](const std::string& role) {
    return detail::serial_hex(detail::load_certificate(file(role + "/cert.pem")).get());
  };
  const std::string planner_before = serial("planner");
  const std::string sonar_cert = slurp(file("sonar/cert.pem"));
  const std::string sonar_key = slurp(file("sonar/key.pem"));
  const std::string sonar_permissions = slurp(file("sonar/permissions.p7s"));
  const std::string planner_key = slurp(file("planner/key.pem"));

  issue(dir_, "planner", Validity{30, 0});
  EXPECT_NE(serial("planner"), planner_before);
  EXPECT_NE(slurp(file("planner/key.pem")), planner_key) << "a new key, not only a new cert";
  EXPECT_EQ(slurp(file("sonar/cert.pem")), sonar_cert);
  EXPECT_EQ(slurp(file("sonar/key.pem")), sonar_key);
  EXPECT_EQ(slurp(file("sonar/permissions.p7s")), sonar_permissions);
  const CheckReport report = check_all(dir_);
  EXPECT_TRUE(report.ok) << report.text;
  EXPECT_FALSE(fs::exists(file("planner/key.pem.tmp")));
}

TEST_F(Security, IssueNamesAMissingCaAndAnUnknownRole) {
  EXPECT_NE(error_of([&] { issue(dir_, "planner", Validity{}); }).find(file("ca.cert.pem")),
            std::string::npos);
  init(dir_, Validity{});
  EXPECT_NE(
      error_of([&] { issue(dir_, "navigator", Validity{}); }).find("unknown role 'navigator'"),
      std::string::npos);
  fs::remove(file("private/ca.key.pem"));
  EXPECT_NE(error_of([&] { issue(dir_, "planner", Validity{}); }).find(file("private/ca.key.pem")),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              init((root_ / "bad").string(), Validity{0, 0});
            }).find("1 to 3650"),
            std::string::npos);
}

TEST_F(Security, TheGrantMatchesTheSubjectFastDdsPrints) {
  init(dir_, Validity{});
  // PKI-DH prints the subject with X509_NAME_print_ex(XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB)
  // and Access-Permissions compares it with the grant's <subject_name>.
  auto cert = detail::load_certificate(file("planner/cert.pem"));
  EXPECT_EQ(detail::subject_rfc2253(cert.get()), "CN=planner,O=Taut");
  const auto grant = documents::read_permissions(slurp(file("planner/permissions.xml")));
  EXPECT_EQ(grant.subject_name, detail::subject_rfc2253(cert.get()));
  // The grant's window covers the certificate's, whatever the local time zone.
  EXPECT_LE(grant.not_before, detail::not_before(cert.get()));
  EXPECT_GE(grant.not_after, detail::not_after(cert.get()));
}

// A cross-check with the openssl command line, as `openssl smime -verify` (and so Fast DDS's
// PKCS7_verify) reads the documents. Skipped where the command is not installed.
TEST_F(Security, OpensslCommandVerifiesTheSignedDocuments) {
  if (std::system("openssl version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no openssl command";
  init(dir_, Validity{});
  const auto run = [](const std::string& cmd) { return std::system((cmd + " 2>&1").c_str()); };
  const std::string ca = file("ca.cert.pem");
  for (const std::string& doc : {file("governance.p7s"), file("planner/permissions.p7s")}) {
    EXPECT_EQ(run("openssl smime -verify -in " + doc + " -CAfile " + ca + " -out /dev/null"), 0)
        << doc;
  }
  EXPECT_EQ(run("openssl verify -CAfile " + ca + " " + file("planner/cert.pem") + " > /dev/null"),
            0);
}

}  // namespace
}  // namespace taut::security
