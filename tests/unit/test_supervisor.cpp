// The launcher's scheduling of its children: SCHED_FIFO at the configured priority reaches the
// child; a child without one runs at normal scheduling.
#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "common/launch/capture.hpp"
#include "common/launch/supervisor.hpp"

namespace taut::launch {
namespace {

// Fields 40 (rt_priority) and 41 (policy) of /proc/PID/stat; the name (field 2) has no spaces here.
std::pair<int, int> rt_of(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string field;
  int rt = -1, policy = -1;
  for (int i = 1; f >> field; ++i) {
    if (i == 40) rt = std::stoi(field);
    if (i == 41) policy = std::stoi(field);
  }
  return {rt, policy};
}

TEST(Supervisor, StartsAChildSchedFifoAtItsPriority) {
  sched_param probe{};
  probe.sched_priority = 3;
  if (::sched_setscheduler(0, SCHED_FIFO, &probe) != 0)
    GTEST_SKIP() << "SCHED_FIFO needs root or CAP_SYS_NICE";
  probe.sched_priority = 0;
  ASSERT_EQ(::sched_setscheduler(0, SCHED_OTHER, &probe), 0);

  Supervisor::Options o;
  o.output = nullptr;
  Supervisor sup(o);
  ChildSpec rt;
  rt.name = "rt";
  rt.argv = {"sleep", "30"};
  rt.restart = RestartPolicy::kNever;
  rt.rt_priority = 7;
  ChildSpec normal = rt;
  normal.name = "normal";
  normal.rt_priority = 0;
  sup.add(rt);
  sup.add(normal);
  sup.start();
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((sup.status("rt").pid == 0 || sup.status("normal").pid == 0 ||
          rt_of(sup.status("rt").pid) != std::pair<int, int>{7, SCHED_FIFO}) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(rt_of(sup.status("rt").pid), (std::pair<int, int>{7, SCHED_FIFO}));
  EXPECT_EQ(rt_of(sup.status("normal").pid), (std::pair<int, int>{0, SCHED_OTHER}));
  sup.stop();
  EXPECT_FALSE(sup.status("rt").running);
}

}  // namespace
}  // namespace taut::launch

namespace taut::launch {
namespace {

TEST(RunCaptured, ArgumentsReachTheProgramAsTheyAreWithNoShell) {
  const std::string marker = "/tmp/taut-run-captured-" + std::to_string(::getpid());
  // Shell syntax in an argument is only text: nothing runs, nothing is created.
  const auto r = run_captured("/bin/echo", {"it's; touch " + marker + " && $(id)"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "it's; touch " + marker + " && $(id)\n");
  EXPECT_NE(::access(marker.c_str(), F_OK), 0);
  // Standard error joins the output only when asked; the exit status comes back.
  const auto e = run_captured("/bin/ls", {"/nonexistent-taut-path"}, true);
  EXPECT_NE(e.status, 0);
  EXPECT_NE(e.out.find("nonexistent-taut-path"), std::string::npos);
  EXPECT_EQ(run_captured("/nonexistent-program", {}).status, 127);
}

}  // namespace
}  // namespace taut::launch
