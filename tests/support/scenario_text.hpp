#pragma once
// Scenario files written as text in a test, edited one key at a time, and what loading says.

#include <gtest/gtest.h>

#include <string>

#include "common/config/config.hpp"
#include "common/scenario/scenario.hpp"

namespace taut::test {

// `s` with the first `from` replaced by `to` (a test whose `from` is not there fails).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Every problem loading `text` as the scenario file `name` reports, or "" if it loads.
inline std::string scenario_error(const std::string& text, const std::string& name) {
  try {
    scenario::load_scenario_text(text, name);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace taut::test
