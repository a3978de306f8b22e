#include "core/idle_cores.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

namespace spreadsim {
namespace {

struct CpuTimes {
  double idle = 0.0, total = 0.0;
};

// Per CPU number: idle (idle + iowait) and total jiffies since boot.
std::map<int, CpuTimes> read_cpu_times() {
  std::map<int, CpuTimes> times;
  std::ifstream stat("/proc/stat");
  std::string line;
  while (std::getline(stat, line)) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream fields(line.substr(3));
    int cpu = 0;
    fields >> cpu;
    CpuTimes t;
    double value = 0.0;
    for (int column = 0; fields >> value; ++column) {
      t.total += value;
      if (column == 3 || column == 4) t.idle += value;
    }
    times[cpu] = t;
  }
  return times;
}

}  // namespace

int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0)
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, CPU_COUNT(&set));
}

int idle_cores(int window_ms) {
  const int usable = usable_cores();
  cpu_set_t set;
  const bool masked = sched_getaffinity(0, sizeof set, &set) == 0;
  const auto before = read_cpu_times();
  std::this_thread::sleep_for(std::chrono::milliseconds(window_ms));
  const auto after = read_cpu_times();
  double idle = 0.0;
  int counted = 0;
  for (const auto& [cpu, end] : after) {
    const auto start = before.find(cpu);
    if (start == before.end() || (masked && !CPU_ISSET(cpu, &set))) continue;
    const double total = end.total - start->second.total;
    if (total <= 0.0) continue;
    idle += (end.idle - start->second.idle) / total;
    ++counted;
  }
  if (counted == 0) return usable;
  return std::clamp(static_cast<int>(std::lround(idle)), 1, usable);
}

}  // namespace spreadsim
