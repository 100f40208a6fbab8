#pragma once
// Shared pieces of the component tests: a participant on the test's private domain.
#include <memory>
#include <string>

#include "common/dds/participant.hpp"
#include "tests/support/process.hpp"

namespace taut::test {

inline std::unique_ptr<dds::Participant> test_participant(int domain, double warp = 1.0) {
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "taut-component-test";
  o.warp = warp;
  return std::make_unique<dds::Participant>(o);
}

inline const dds::TopicSpec& spec_of(std::string_view type_name) {
  for (const auto& t : dds::topics::kAll) {
    if (t.type_name == type_name) return t;
  }
  throw std::logic_error("no topic for type");
}

}  // namespace taut::test
