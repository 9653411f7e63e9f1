#pragma once
// Clocks of this process, for the start-up and CPU-time figures a run logs (never in results:
// they depend on the machine and its load).

namespace ob {

//! [s] wall time since the kernel started this process (its exec), from the start time in
//! /proc/self/stat (clock-tick resolution: 10 ms); negative when that cannot be read. It counts
//! what happens before main(): loading and relocating the shared libraries.
double secondsSinceProcessStart();

//! [s] CPU time (user + system) of this process so far, all its threads, from its exec.
double processCpuSeconds();

}  // namespace ob
