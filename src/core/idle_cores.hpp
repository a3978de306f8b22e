#pragma once
// How many threads a run can use without waiting on other processes: a thread that shares its
// core with a busy process is descheduled for whole time slices, and every other thread then
// waits for it at each step's barriers (on 2 cores with one busy, 2 threads ran the demo's spread
// slower than 1).
namespace spreadsim {

// The CPUs this process may run on (its affinity mask).
int usable_cores();

// Of those, how many were idle over the last `window_ms` (their idle time in /proc/stat, summed
// and rounded to the nearest core), at least 1. Where /proc/stat cannot be read: usable_cores().
int idle_cores(int window_ms = 100);

}  // namespace spreadsim
