/* taut-cyclone-peer: another vendor's DDS (Eclipse Cyclone DDS, C API) on a Taut domain, as an
 * outsider would join it: no security. For SECONDS it publishes a MissionGoal at 10 Hz on
 * taut/mission_goal (reliable, transient local: what the components' goal readers ask for) and
 * reads taut/vehicle_state and taut/health; then it prints one line of counts and exits 0:
 *   goal_readers_matched=N vehicle_state_writers_matched=N vehicle_state_samples=N health_samples=N
 * Discovery stays on 127.0.0.1 by unicast (no multicast on lo), as Taut's own profiles do.
 *   taut-cyclone-peer DOMAIN SECONDS [--ros2]
 * With --ros2 it uses ROS 2's names, as a ROS 2 node on Cyclone DDS would see Taut run with
 * --names ros2: topics rt/taut/..., types taut::msg::dds_::..._.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "health.h"
#include "mission_goal.h"
#include "vehicle_state.h"

static const char* kConfig =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces>"
    "<NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

static int fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "taut-cyclone-peer: %s: %s\n", what, dds_strretcode(rc));
  return 1;
}

/* Takes every available sample of `reader`; returns how many were valid. */
static int take_all(dds_entity_t reader) {
  int n = 0;
  for (;;) {
    void* samples[16] = {0};
    dds_sample_info_t infos[16];
    const dds_return_t got = dds_take(reader, samples, infos, 16, 16);
    if (got <= 0) break;
    for (int i = 0; i < got; ++i) n += infos[i].valid_data ? 1 : 0;
    dds_return_loan(reader, samples, got);
  }
  return n;
}

int main(int argc, char** argv) {
  const int ros2 = argc == 4 && strcmp(argv[3], "--ros2") == 0;
  if (argc != 3 && !ros2) {
    fprintf(stderr, "usage: taut-cyclone-peer DOMAIN SECONDS [--ros2]\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double seconds = atof(argv[2]);
  const dds_entity_t d = dds_create_domain(domain, kConfig);
  if (d < 0) return fail("dds_create_domain", d);
  const dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) return fail("dds_create_participant", pp);

  /* The same types under ROS 2's type names (the descriptors are copied, their name replaced). */
  dds_topic_descriptor_t goal_desc = taut_msg_MissionGoal_desc;
  dds_topic_descriptor_t state_desc = taut_msg_VehicleState_desc;
  dds_topic_descriptor_t health_desc = taut_msg_Health_desc;
  if (ros2) {
    goal_desc.m_typename = "taut::msg::dds_::MissionGoal_";
    state_desc.m_typename = "taut::msg::dds_::VehicleState_";
    health_desc.m_typename = "taut::msg::dds_::Health_";
  }
  const dds_entity_t goal_topic = dds_create_topic(
      pp, &goal_desc, ros2 ? "rt/taut/mission_goal" : "taut/mission_goal", NULL, NULL);
  const dds_entity_t state_topic = dds_create_topic(
      pp, &state_desc, ros2 ? "rt/taut/vehicle_state" : "taut/vehicle_state", NULL, NULL);
  const dds_entity_t health_topic =
      dds_create_topic(pp, &health_desc, ros2 ? "rt/taut/health" : "taut/health", NULL, NULL);
  if (goal_topic < 0 || state_topic < 0 || health_topic < 0) return fail("dds_create_topic", -1);

  dds_qos_t* wq = dds_create_qos();
  dds_qset_reliability(wq, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(wq, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(wq, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t writer = dds_create_writer(pp, goal_topic, wq, NULL);
  dds_delete_qos(wq);
  if (writer < 0) return fail("dds_create_writer", writer);
  const dds_entity_t state_reader = dds_create_reader(pp, state_topic, NULL, NULL);
  const dds_entity_t health_reader = dds_create_reader(pp, health_topic, NULL, NULL);
  if (state_reader < 0 || health_reader < 0) return fail("dds_create_reader", -1);

  taut_msg_MissionGoal goal;
  memset(&goal, 0, sizeof goal);
  goal.mission_id = "outsider";
  goal.goal_m.x = 100;
  goal.goal_m.y = -200;
  goal.goal_tolerance_m = 5;
  goal.desired_speed_mps = 1.5;
  goal.clearance_m = 10;

  int state_samples = 0, health_samples = 0;
  const dds_time_t end = dds_time() + (dds_time_t)(seconds * 1e9);
  while (dds_time() < end) {
    goal.header.seq += 1;
    dds_write(writer, &goal);
    state_samples += take_all(state_reader);
    health_samples += take_all(health_reader);
    dds_sleepfor(DDS_MSECS(100));
  }
  dds_publication_matched_status_t pub;
  dds_subscription_matched_status_t sub;
  dds_get_publication_matched_status(writer, &pub);
  dds_get_subscription_matched_status(state_reader, &sub);
  printf(
      "goal_readers_matched=%u vehicle_state_writers_matched=%u vehicle_state_samples=%d "
      "health_samples=%d\n",
      pub.total_count, sub.total_count, state_samples, health_samples);
  dds_delete(d);
  return 0;
}
