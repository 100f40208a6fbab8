// A soak's report: legs added up, the verdict, and each process's usage over the soak.
#include <gtest/gtest.h>

#include "common/summaries/soak_report.hpp"

namespace taut::analysis {
namespace {

RunSummary leg(std::uint64_t misses, std::uint64_t samples, double travel_s) {
  RunSummary s;
  s.outcome = "goal_reached";
  s.deadline_misses_total = misses;
  s.deadline_samples = samples;
  s.travel_time_s = travel_s;
  s.topics["taut/vehicle_state"].offered = misses;
  s.topics["taut/vehicle_state"].samples = samples;
  return s;
}

TEST(SoakReport, AddsUpLegsAndHoldsThemToTheBudget) {
  SoakReport r;
  r.legs = 3;
  r.totals.count_leg("goal_reached", false);
  r.totals.add(leg(2, 10000, 100), {0.05, 0.07}, {0.001});
  r.totals.count_leg("goal_reached", false);
  r.totals.add(leg(4, 10000, 110), {0.06}, {0.002});
  r.totals.count_leg("timeout", true);  // cut by the soak's end: no failure
  r.totals.add(leg(0, 5000, 20), {}, {});
  EXPECT_EQ(r.totals.outcomes.at("goal_reached"), 2);
  EXPECT_EQ(r.totals.outcomes.at("cut_at_end"), 1);
  EXPECT_EQ(r.totals.failed, 0);
  EXPECT_EQ(r.totals.misses, 6u);
  EXPECT_DOUBLE_EQ(r.totals.misses_per_10k(), 1e4 * 6 / 25000);
  EXPECT_DOUBLE_EQ(r.totals.sim_s, 230);
  EXPECT_EQ(r.totals.topics.at("taut/vehicle_state").offered, 6u);
  EXPECT_EQ(r.totals.ping_ages_s.size(), 3u);
  EXPECT_TRUE(r.passed());
  const std::string json = soak_json(r);
  EXPECT_NE(json.find("\"passed\":true"), std::string::npos) << json;
  EXPECT_NE(soak_text(r).find("6 over 25000 samples: 2.4 per 10,000"), std::string::npos)
      << soak_text(r);

  SoakReport timed_out = r;
  timed_out.totals.count_leg("timeout", false);
  EXPECT_EQ(timed_out.totals.failed, 1);
  EXPECT_FALSE(timed_out.passed());
  SoakReport held = r;
  RunSummary h = leg(0, 100, 1);
  h.safe_hold_entries = 1;
  held.totals.add(h, {}, {});
  EXPECT_FALSE(held.passed());
  SoakReport missed = r;
  missed.totals.add(leg(1000, 100, 1), {}, {});
  EXPECT_GT(missed.totals.misses_per_10k(), missed.budget.misses_per_10k);
  EXPECT_FALSE(missed.passed());
  SoakReport restarted = r;
  restarted.restarts = 1;
  EXPECT_FALSE(restarted.passed());
}

// RSS growth is fitted after the warm-up: a process that allocates once at start and then
// holds steady grows by 0 KiB/h, one that leaks 1 KiB/s by 3600 KiB/h.
TEST(ProcessUsage, GrowthIsFittedAfterTheWarmUp) {
  std::vector<UsageSample> samples;
  for (int i = 0; i <= 100; ++i) {
    const double t = i;
    samples.push_back({t, "taut-steady", "h", 1, 0.1 * t, i < 10 ? 1000.0 * i : 10000.0});
    samples.push_back({t, "taut-leaky", "h", 2, 0.5 * t, 5000 + t});
  }
  const auto s = summarize_usage(samples, 20);
  ASSERT_EQ(s.size(), 2u);
  const auto& leaky = s[0].component == "taut-leaky" ? s[0] : s[1];
  const auto& steady = s[0].component == "taut-leaky" ? s[1] : s[0];
  EXPECT_NEAR(leaky.rss_growth_kib_per_h, 3600, 1e-6);
  EXPECT_NEAR(steady.rss_growth_kib_per_h, 0, 1e-6);
  EXPECT_NEAR(leaky.cpu_percent, 50, 1e-6);
  EXPECT_NEAR(steady.cpu_percent, 10, 1e-6);
  EXPECT_EQ(steady.rss_max_kib, 10000);
}

}  // namespace
}  // namespace taut::analysis
