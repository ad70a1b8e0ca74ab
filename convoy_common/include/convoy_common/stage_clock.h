// StageClock: what one pipeline stage spent on one camera frame, for latency instrumentation
// (convoy_msgs/StageTiming). ROS-free, header-only.
//
//   convoy_common::StageClock clock;       // at the top of the callback
//   ... the stage's work ...
//   timing.cpu_ms = clock.cpuMs();          // CPU time of this thread since construction, ms
//   timing.start_mono_s = clock.startMonoS();
//   timing.end_mono_s = convoy_common::StageClock::monoS();
//
// CLOCK_MONOTONIC is one clock for every process on a host, so start and end times of different
// stages (nodelets in one manager or nodes in several processes) can be subtracted.
#pragma once

#include <time.h>

namespace convoy_common
{
class StageClock
{
public:
  StageClock() : start_cpu_s_(cpuS()), start_mono_s_(monoS()) {}

  /// CPU time this thread spent since construction, ms.
  double cpuMs() const { return 1e3 * (cpuS() - start_cpu_s_); }
  /// CLOCK_MONOTONIC at construction, s.
  double startMonoS() const { return start_mono_s_; }

  /// CLOCK_MONOTONIC now, s.
  static double monoS() { return read(CLOCK_MONOTONIC); }
  /// This thread's CPU clock now, s.
  static double cpuS() { return read(CLOCK_THREAD_CPUTIME_ID); }

private:
  static double read(clockid_t id)
  {
    timespec ts{};
    clock_gettime(id, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  double start_cpu_s_;
  double start_mono_s_;
};

}  // namespace convoy_common
