// PlanControl's process CPU-time deadline: the per-call safety limit that machine load does not
// bring closer (a sleeping or descheduled process uses no CPU), unlike the wall deadline.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "planner/motion/motion_types.h"
#include "planner/motion/plan_control.h"

namespace attache::motion {
namespace {

/// CPU budget of the control under test [s].
constexpr double kCpuBudget = 0.3;
/// Wall time slept with the CPU budget running: longer than it, so a wall-clock limit would pass.
constexpr auto kSleep = std::chrono::milliseconds(700);
/// CPU burnt past the deadline before it must read as expired [s].
constexpr double kCpuMargin = 0.05;
/// Give up burning after this much wall time (a starved machine); the test then fails.
constexpr auto kBurnGiveUp = std::chrono::seconds(120);

/// Spins until the process has used `seconds` of CPU (from now) or kBurnGiveUp of wall time
/// passed; returns whether the CPU target was reached.
bool burn_cpu(double seconds) {
  const double target = PlanControl::process_cpu_seconds() + seconds;
  const auto give_up = std::chrono::steady_clock::now() + kBurnGiveUp;
  volatile double sink = 0;
  while (PlanControl::process_cpu_seconds() < target) {
    for (int k = 0; k < 10000; ++k) sink = sink + std::sqrt(static_cast<double>(k));
    if (std::chrono::steady_clock::now() > give_up) return false;
  }
  return true;
}

TEST(PlanControl, ProcessCpuClockAdvancesWithWork) {
  const double t0 = PlanControl::process_cpu_seconds();
  EXPECT_GT(t0, 0.0);
  ASSERT_TRUE(burn_cpu(kCpuMargin));
  EXPECT_GE(PlanControl::process_cpu_seconds(), t0 + kCpuMargin);
}

TEST(PlanControl, CpuDeadlineIgnoresSleepAndPassesAfterBurningCpu) {
  const PlanControl none;
  EXPECT_FALSE(none.expired());
  const PlanControl c = PlanControl{}.with_cpu_budget(kCpuBudget);
  EXPECT_FALSE(c.expired());
  EXPECT_FALSE(c.should_stop());
  // Waiting (as a process starved of a core waits) uses no CPU: a wall-clock limit of
  // kCpuBudget would have passed, the CPU one must not.
  std::this_thread::sleep_for(kSleep);
  EXPECT_FALSE(c.expired()) << "the CPU deadline advanced with the wall clock";
  ASSERT_TRUE(burn_cpu(kCpuBudget + kCpuMargin)) << "could not burn the CPU budget";
  EXPECT_TRUE(c.expired());
  EXPECT_TRUE(c.should_stop());
  EXPECT_EQ(stop_status(c), PlanStatus::TimedOut);
  EXPECT_FALSE(none.expired());
}

TEST(PlanControl, CpuBudgetKeepsTheEarlierDeadlineAndTheWallDeadline) {
  const PlanControl c = PlanControl{}.with_cpu_budget(kCpuBudget);
  // A later or no budget keeps the earlier deadline; a sooner one replaces it.
  EXPECT_EQ(c.with_cpu_budget(1000.0).cpu_deadline, c.cpu_deadline);
  EXPECT_EQ(c.with_cpu_budget(0).cpu_deadline, c.cpu_deadline);
  EXPECT_LT(c.with_cpu_budget(kCpuBudget / 10).cpu_deadline, c.cpu_deadline);
  // The wall deadline (the run's --time-limit) still works alongside it.
  const PlanControl wall = c.with_budget(1e-3);
  EXPECT_EQ(wall.cpu_deadline, c.cpu_deadline);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(wall.expired());
  EXPECT_FALSE(c.expired());
}

}  // namespace
}  // namespace attache::motion
