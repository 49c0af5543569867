// Wall-clock timing for the CLI's progress, benchmarks and manifests.
#pragma once
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace eyetooth {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds elapsed since t.
inline double msSince(SteadyClock::time_point t) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t).count();
}

// "m:ss" for a progress bar's ETA; "--:--" when unknown (negative, NaN or absurd).
inline std::string formatEta(double seconds) {
  if (!(seconds >= 0) || seconds > 1e6) return "--:--";
  const int t = int(std::lround(seconds));
  char b[32];
  std::snprintf(b, sizeof b, "%d:%02d", t / 60, t % 60);
  return b;
}

}  // namespace eyetooth
