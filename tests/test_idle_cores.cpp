// core/idle_cores.hpp: a core kept busy is not counted as idle.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/idle_cores.hpp"

namespace spreadsim {
namespace {

TEST(IdleCores, ABusyCoreIsNotIdle) {
  const int usable = usable_cores();
  ASSERT_GE(usable, 1);
  const int quiet = idle_cores(50);
  EXPECT_GE(quiet, 1);
  EXPECT_LE(quiet, usable);

  std::atomic<bool> stop{false};
  std::thread spinner([&] {
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  const int busy = idle_cores(200);
  stop = true;
  spinner.join();
  EXPECT_GE(busy, 1);
  EXPECT_LE(busy, std::max(1, usable - 1));
}

}  // namespace
}  // namespace spreadsim
