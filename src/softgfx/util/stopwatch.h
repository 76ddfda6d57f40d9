// Wall-clock timing of the stages for the `time_ms` fields of the commands' --json answers.
#pragma once

#include <chrono>

namespace softgfx {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds elapsed since t0 on the steady clock.
inline double ms_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

}  // namespace softgfx
