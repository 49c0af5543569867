// Wall-clock timing for the CLI's progress, benchmarks and manifests.
#pragma once
#include <chrono>

namespace eyetooth {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds elapsed since t.
inline double msSince(SteadyClock::time_point t) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t).count();
}

}  // namespace eyetooth
