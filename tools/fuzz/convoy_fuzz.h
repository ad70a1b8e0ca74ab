// Shared helpers of the convoy libFuzzer harnesses (tools/fuzz/README in docs/robustness.md).
//
// A harness asserts on what the core returns, not only that it returns: FUZZ_CHECK prints the
// broken invariant and aborts, which libFuzzer reports as a crash and saves the input.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <fuzzer/FuzzedDataProvider.h>

#define FUZZ_CHECK(cond, ...)                                                                  \
  do                                                                                           \
  {                                                                                            \
    if (!(cond))                                                                               \
    {                                                                                          \
      std::fprintf(stderr, "\nFUZZ_CHECK failed at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                                       \
      std::fprintf(stderr, "\n");                                                              \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)

namespace convoy_fuzz
{
/// A double for an input field: mostly in [lo, hi] (where real data lives), sometimes one of the
/// values that break arithmetic (NaN, +-inf, +-0, huge, tiny, denormal), sometimes any bit pattern.
inline double pickDouble(FuzzedDataProvider& in, double lo, double hi)
{
  static const double kSpecial[] = { std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     0.0,
                                     -0.0,
                                     1e300,
                                     -1e300,
                                     std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::lowest(),
                                     1e-300,
                                     std::numeric_limits<double>::denorm_min(),
                                     1e15,
                                     -1e15,
                                     1e-9,
                                     lo,
                                     hi };
  constexpr unsigned kNumSpecial = sizeof(kSpecial) / sizeof(kSpecial[0]);
  const std::uint8_t sel = in.ConsumeIntegral<std::uint8_t>();
  if (sel < 200)
    return in.ConsumeFloatingPointInRange<double>(lo, hi);
  if (sel < 240)
    return kSpecial[sel % kNumSpecial];
  const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// A double guaranteed finite and in [lo, hi] (for parameters that are validated upstream).
inline double pickInRange(FuzzedDataProvider& in, double lo, double hi)
{
  return in.ConsumeFloatingPointInRange<double>(lo, hi);
}

}  // namespace convoy_fuzz
