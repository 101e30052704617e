#pragma once
// Wall-clock timing of pipeline stages (steady clock, seconds).
#include <chrono>

namespace regolith {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed since t0.
inline double SecondsSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace regolith
