// Publishes VehicleState samples on Taut's topic with Taut's QoS profile, from outside Taut:
// only the installed headers, types and QoS file. The x position is a distance computed with
// taut::geometry, so the pure library links too.
//   publish_state DOMAIN SECONDS
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "common/geometry/geometry.hpp"
#include "taut/msg/vehicle_state.h"
#include "taut/msg/vehicle_statePubSubTypes.h"

using namespace eprosima::fastdds::dds;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: publish_state DOMAIN SECONDS\n");
    return 2;
  }
  auto* factory = DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(TAUT_QOS_XML) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "publish_state: cannot load %s\n", TAUT_QOS_XML);
    return 1;
  }
  DomainParticipant* p = factory->create_participant_with_profile(
      static_cast<DomainId_t>(std::atoi(argv[1])), "taut.participant");
  if (!p) return 1;
  TypeSupport type(new taut::msg::VehicleStatePubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("taut/vehicle_state", type.get_type_name(), TOPIC_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataWriter* w = pub->create_datawriter_with_profile(topic, "taut.vehicle_state");
  if (!topic || !pub || !w) return 1;
  const double x = taut::geometry::bg::distance(taut::geometry::Point(0, 0),
                                                taut::geometry::Point(30, 40));  // 50 m
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::atof(argv[2]));
  std::uint64_t seq = 0;
  while (std::chrono::steady_clock::now() < end) {
    taut::msg::VehicleState s;
    s.header().seq(++seq);
    s.nav().x_m(x);
    s.truth().x_m(x);
    s.u_mps(1.5);
    w->write(&s);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  return 0;
}
