// DDS Security (Fast DDS's builtin PKI-DH, Access-Permissions and AES-GCM-GMAC plugins) with the
// material `taut security init` makes: outsiders see nothing and are heard by no one, each
// identity gets exactly its own topics, and bad material stops a process before it joins.
//
// The negative checks ("never arrives") watch a window in which a positive control, over the
// same domain, must succeed: a secure monitor discovering the same component and an authorised
// writer reaching the same reader. The window is then long enough to have seen the outsider.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/security/security.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
namespace fs = std::filesystem;
using test::Process;

class Secure : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(fs::temp_directory_path() /
                           ("taut-security-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    security::init(*dir_, security::Validity{});
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static const std::string& dir() { return *dir_; }

  static std::unique_ptr<dds::Participant> participant(int domain, const std::string& role,
                                                       const std::string& dir = *dir_) {
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "taut-security-test-" + role;
    o.security_dir = dir;
    o.security_role = role;
    return std::make_unique<dds::Participant>(o);
  }

  // A component binary on `domain` with --security.
  static std::unique_ptr<Process> component(const std::string& binary, int domain,
                                            const std::string& dir = *dir_) {
    return std::make_unique<Process>(std::vector<std::string>{test::bin(binary), "--domain",
                                                              std::to_string(domain), "--security",
                                                              dir, "--no-memory-lock"});
  }

 private:
  static inline std::string* dir_ = nullptr;
};

// The newest Health of `component` in `reader`'s samples so far, kept in `last`.
bool newest_health(dds::Reader<msg::Health>& reader, const std::string& component,
                   msg::Health& last) {
  std::vector<msg::Health> got;
  reader.take(got, 0.0);
  bool found = false;
  for (const auto& h : got) {
    if (h.component_name() == component) {
      last = h;
      found = true;
    }
  }
  return found;
}

const msg::TopicHealth* topic_health(const msg::Health& h, const std::string& topic,
                                     bool is_writer) {
  for (const auto& t : h.topics()) {
    if (t.topic() == topic && t.is_writer() == is_writer) return &t;
  }
  return nullptr;
}

// The topics of the endpoints a participant's discovery reports from other participants (Fast
// DDS reports a participant's own endpoints too; those are left out).
class DiscoveryCount : public dds::fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(dds::fdds::DomainParticipant* p,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) {
      add(p, info.info.guid(), info.info.topicName().to_string());
    }
  }
  void on_subscriber_discovery(dds::fdds::DomainParticipant* p,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER) {
      add(p, info.info.guid(), info.info.topicName().to_string());
    }
  }
  std::set<std::string> topics() const {
    std::lock_guard lock(mutex_);
    return topics_;
  }

 private:
  void add(dds::fdds::DomainParticipant* p, const eprosima::fastrtps::rtps::GUID_t& guid,
           std::string topic) {
    if (guid.guidPrefix == p->guid().guidPrefix) return;
    std::lock_guard lock(mutex_);
    topics_.insert(std::move(topic));
  }
  mutable std::mutex mutex_;
  std::set<std::string> topics_;
};

msg::MissionGoal goal_at(double x, double y) {
  msg::MissionGoal g;
  g.mission_id("security-test");
  g.goal_m().x(x);
  g.goal_m().y(y);
  g.goal_tolerance_m(5);
  g.desired_speed_mps(1.5);
  g.clearance_m(10);
  return g;
}

// A plain participant (Fast DDS without security) on the domain of a secure planner: it
// discovers none of the planner's endpoints, and the MissionGoal it publishes for 3 s never
// reaches the planner's reader, while a secure monitor sees the planner's Health and the
// mission identity's goal reaches that reader.
TEST_F(Secure, AnOutsiderDiscoversNoEndpointAndItsGoalNeverArrives) {
  const int domain = test::private_domain(60);
  auto planner = component("taut-planner", domain);

  DiscoveryCount seen;
  dds::ParticipantOptions plain;
  plain.domain_id = domain;
  plain.name = "outsider";
  plain.listener = &seen;
  auto outsider = std::make_unique<dds::Participant>(plain);
  dds::Writer<msg::MissionGoal> forged(*outsider, dds::topics::kMissionGoal);
  dds::Reader<msg::Health> outsider_health(*outsider, dds::topics::kHealth);
  // The outsider's discovery works: it sees another plain participant's writer.
  plain.name = "outsider-peer";
  plain.listener = nullptr;
  dds::Participant peer(plain);
  const dds::TopicSpec control{"control/health", dds::topics::kHealth.type_name,
                               dds::topics::kHealth.qos_profile, 0.0};
  dds::Writer<msg::Health> control_writer(peer, control);

  auto monitor = participant(domain, "monitor");
  dds::Reader<msg::Health> health(*monitor, dds::topics::kHealth);
  msg::Health last;
  ASSERT_TRUE(test::wait_until([&] { return newest_health(health, "taut-planner", last); }, 20))
      << "no Health from the secure planner; its stderr:\n"
      << planner->err();

  const auto t0 = std::chrono::steady_clock::now();
  while (test::since(t0) < 3.0) {
    auto g = goal_at(100, -200);
    forged.write(g, 0, 0, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // One more Health after the window, so it counts every forged sample that could have arrived.
  const auto seen_at = test::since(t0);
  ASSERT_TRUE(test::wait_until(
      [&] {
        return newest_health(health, "taut-planner", last) && test::since(t0) > seen_at + 1.5;
      },
      10));
  const auto* goal_reader = topic_health(last, "taut/mission_goal", false);
  ASSERT_NE(goal_reader, nullptr);
  EXPECT_EQ(goal_reader->matched(), 0u);
  EXPECT_EQ(goal_reader->samples(), 0u);
  EXPECT_EQ(forged.counters().matched, 0u);
  std::vector<msg::Health> overheard;
  outsider_health.take(overheard, 0.0);
  EXPECT_TRUE(overheard.empty()) << overheard.size() << " Health samples reached the outsider";
  const auto topics = seen.topics();
  EXPECT_EQ(topics.count("control/health"), 1u) << "the outsider's discovery saw nothing at all";
  for (const auto& topic : topics) {
    EXPECT_TRUE(topic.rfind("taut/", 0) != 0) << "the outsider discovered an endpoint of " << topic;
  }

  // The control: the mission identity's goal reaches the same reader.
  auto mission = participant(domain, "mission");
  dds::Writer<msg::MissionGoal> goal(*mission, dds::topics::kMissionGoal);
  ASSERT_TRUE(test::wait_until([&] { return goal.counters().matched > 0; }, 20));
  auto g = goal_at(300, 0);
  ASSERT_TRUE(goal.write(g, 0, 0, 0));
  EXPECT_TRUE(test::wait_until(
      [&] {
        newest_health(health, "taut-planner", last);
        const auto* r = topic_health(last, "taut/mission_goal", false);
        return r && r->samples() == 1;
      },
      10))
      << "the mission identity's goal did not reach the planner";
  planner->signal(SIGTERM);
  EXPECT_EQ(planner->wait(10), 0) << planner->err();
}

// The counts taut-cyclone-peer prints, by name; -1 when one is missing.
long peer_count(const std::string& out, const std::string& name) {
  const auto at = out.find(name + "=");
  return at == std::string::npos ? -1 : std::stol(out.substr(at + name.size() + 1));
}

// Another vendor's DDS (Cyclone DDS) as the outsider. On a plain domain it matches the vehicle
// simulator both ways (the control: it interoperates); on a secure one it matches nothing and
// receives nothing, and its goals never reach the planner.
TEST_F(Secure, AnotherVendorsOutsiderIsNotAdmitted) {
  {
    const int domain = test::private_domain(64);
    Process vehicle(
        {test::bin("taut-vehicle"), "--domain", std::to_string(domain), "--no-memory-lock"});
    const auto r = test::run({test::bin("taut-cyclone-peer"), std::to_string(domain), "4"}, 30);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GE(peer_count(r.out, "goal_readers_matched"), 1) << r.out;
    EXPECT_GE(peer_count(r.out, "vehicle_state_writers_matched"), 1) << r.out;
    EXPECT_GT(peer_count(r.out, "vehicle_state_samples"), 0) << r.out;
    vehicle.signal(SIGTERM);
    EXPECT_EQ(vehicle.wait(10), 0);
  }
  const int domain = test::private_domain(65);
  auto vehicle = component("taut-vehicle", domain);
  auto planner = component("taut-planner", domain);
  auto monitor = participant(domain, "monitor");
  dds::Reader<msg::Health> health(*monitor, dds::topics::kHealth);
  msg::Health from_vehicle, from_planner;
  int seen = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        std::vector<msg::Health> got;
        health.take(got, 0.0);
        for (const auto& h : got) {
          if (h.component_name() == "taut-vehicle") seen |= 1;
          if (h.component_name() == "taut-planner") {
            seen |= 2;
            from_planner = h;
          }
        }
        return seen == 3;
      },
      20));
  const auto r = test::run({test::bin("taut-cyclone-peer"), std::to_string(domain), "4"}, 30);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(peer_count(r.out, "goal_readers_matched"), 0) << r.out;
  EXPECT_EQ(peer_count(r.out, "vehicle_state_writers_matched"), 0) << r.out;
  EXPECT_EQ(peer_count(r.out, "vehicle_state_samples"), 0) << r.out;
  EXPECT_EQ(peer_count(r.out, "health_samples"), 0) << r.out;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(test::wait_until(
      [&] { return newest_health(health, "taut-planner", from_planner) && test::since(t0) > 1.5; },
      10));
  const auto* goal_reader = topic_health(from_planner, "taut/mission_goal", false);
  ASSERT_NE(goal_reader, nullptr);
  EXPECT_EQ(goal_reader->samples(), 0u);
  EXPECT_EQ(goal_reader->matched(), 0u);
  for (auto* p : {vehicle.get(), planner.get()}) {
    p->signal(SIGTERM);
    EXPECT_EQ(p->wait(10), 0) << p->err();
  }
}

// A monitor reads VehicleState from a secure vehicle simulator, but may not write a goal.
TEST_F(Secure, AMonitorReadsButMayNotWriteTheGoal) {
  const int domain = test::private_domain(61);
  auto vehicle = component("taut-vehicle", domain);
  auto monitor = participant(domain, "monitor");
  dds::Reader<msg::VehicleState> state(*monitor, dds::topics::kVehicleState);
  std::vector<msg::VehicleState> got;
  EXPECT_TRUE(test::wait_until([&] { return state.take(got, 0.0) > 0; }, 20))
      << "no VehicleState reached the monitor; the vehicle's stderr:\n"
      << vehicle->err();
  try {
    dds::Writer<msg::MissionGoal> w(*monitor, dds::topics::kMissionGoal);
    ADD_FAILURE() << "the monitor identity created a MissionGoal writer";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("not allowed by the permissions of 'monitor'"),
              std::string::npos)
        << e.what();
  }
  vehicle->signal(SIGTERM);
  EXPECT_EQ(vehicle->wait(10), 0) << vehicle->err();
}

// The planner's identity writes PlannedPath and reads ObstacleMap, and nothing of the autopilot's.
TEST_F(Secure, ThePlannerMayNotCommandTheActuators) {
  const int domain = test::private_domain(62);
  auto planner = participant(domain, "planner");
  dds::Writer<msg::PlannedPath> path(*planner, dds::topics::kPlannedPath);
  dds::Reader<msg::ObstacleMap> map(*planner, dds::topics::kObstacleMap);
  const auto refused = [&](auto make) {
    try {
      make();
    } catch (const dds::DdsError& e) {
      return std::string(e.what()).find("not allowed by the permissions of 'planner'") !=
             std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused(
      [&] { dds::Writer<msg::ActuatorCommand> w(*planner, dds::topics::kActuatorCommand); }));
  EXPECT_TRUE(
      refused([&] { dds::Writer<msg::VehicleState> w(*planner, dds::topics::kVehicleState); }));
  // Without security the same participant settings create it: the refusal is the permissions'.
  dds::ParticipantOptions plain = planner->options();
  plain.security_dir.clear();
  dds::Participant open(plain);
  EXPECT_NO_THROW(dds::Writer<msg::ActuatorCommand>(open, dds::topics::kActuatorCommand));
}

// A copy of the security directory, to spoil one file of.
std::string copy_of(const std::string& dir, const std::string& name) {
  const std::string out = dir + "-" + name;
  fs::remove_all(out);
  fs::copy(dir, out, fs::copy_options::recursive);
  return out;
}

// Each is refused at start, naming the file, with the process exiting before it joins.
TEST_F(Secure, BadMaterialIsRefusedAtStartNamingTheFile) {
  const int domain = test::private_domain(63);
  struct Case {
    std::string name, dir, file, says;
  };
  std::vector<Case> cases;
  {  // a permissions document altered after signing: the planner grants itself the actuators
    const std::string d = copy_of(dir(), "tampered");
    const std::string p = d + "/planner/permissions.p7s";
    std::string text = test::slurp(p);
    const auto at = text.find("taut/planned_path");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, std::string("taut/planned_path").size(), "taut/actuator_command");
    std::ofstream(p, std::ios::trunc) << text;
    cases.push_back({"tampered permissions", d, p, "signature"});
  }
  {  // an identity from another CA
    const std::string other = dir() + "-other-ca";
    fs::remove_all(other);
    security::init(other, security::Validity{});
    const std::string d = copy_of(dir(), "foreign");
    for (const char* f : {"cert.pem", "key.pem"}) {
      fs::copy_file(other + "/planner/" + f, d + "/planner/" + f,
                    fs::copy_options::overwrite_existing);
    }
    fs::remove_all(other);
    cases.push_back({"certificate of another CA", d, d + "/planner/cert.pem", "not issued by"});
  }
  {  // an expired certificate: valid for one day, ten days ago
    const std::string d = copy_of(dir(), "expired");
    security::issue(d, "planner", security::Validity{1, -10 * 86400});
    cases.push_back({"expired certificate", d, d + "/planner/cert.pem", "expired"});
  }
  {  // no private key
    const std::string d = copy_of(dir(), "nokey");
    fs::remove(d + "/planner/key.pem");
    cases.push_back({"missing key", d, d + "/planner/key.pem", ""});
  }
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto r = test::run({test::bin("taut-planner"), "--domain", std::to_string(domain),
                              "--security", c.dir, "--no-memory-lock"},
                             20);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    // Refused before the participant exists: no Health was ever published.
    EXPECT_EQ(r.err.find("could not create a DDS participant"), std::string::npos) << r.err;
    fs::remove_all(c.dir);
  }
}

// `taut launch --security` on a system with a discovery server is refused, naming the option:
// Fast DDS 2.9's server cannot serve secure participants.
TEST_F(Secure, LaunchRefusesSecurityWithADiscoveryServer) {
  const auto r = test::run(
      {test::bin("taut"), "launch", std::string(TAUT_SOURCE_DIR) + "/deploy/systems/two-hosts.yaml",
       "--machine", "a", "--security", dir(), "--for", "1"},
      20);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--security: Fast DDS 2.9's discovery server cannot serve secure "
                       "participants"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("processes on domain"), std::string::npos) << "it started: " << r.out;

  // A bad identity of this machine's is named before any process starts.
  const std::string d = copy_of(dir(), "launch");
  fs::remove(d + "/autopilot/key.pem");
  const auto bad = test::run(
      {test::bin("taut"), "launch", std::string(TAUT_SOURCE_DIR) + "/deploy/systems/local.yaml",
       "--security", d, "--for", "1"},
      20);
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find(d + "/autopilot/key.pem"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out.find("processes on domain"), std::string::npos) << "it started: " << bad.out;
  fs::remove_all(d);
}

// Each component's interface (--print-interface) is what its identity's permissions allow.
TEST_F(Secure, EachComponentsInterfaceIsWhatItsPermissionsAllow) {
  for (const char* c : {"vehicle", "sonar", "modeller", "planner", "autopilot"}) {
    SCOPED_TRACE(c);
    const auto* role = security::find_role(c);
    ASSERT_NE(role, nullptr);
    const auto r = test::run({test::bin(std::string("taut-") + c), "--print-interface"});
    ASSERT_EQ(r.code, 0);
    const auto outputs_at = r.out.find("outputs:");
    std::set<std::string> in, out;
    for (const auto& t : dds::topics::kAll) {
      const std::string line = "topic: " + std::string(t.name) + "\n";
      for (auto at = r.out.find(line); at != std::string::npos; at = r.out.find(line, at + 1)) {
        (at < outputs_at ? in : out).insert(std::string(t.name));
      }
    }
    EXPECT_EQ(out, std::set<std::string>(role->publishes.begin(), role->publishes.end()));
    EXPECT_EQ(in, std::set<std::string>(role->subscribes.begin(), role->subscribes.end()));
  }
}

}  // namespace
}  // namespace taut
