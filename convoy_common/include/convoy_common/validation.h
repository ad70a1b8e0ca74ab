// Parameter validation with one error format, shared by every component's params struct.
// ROS-free, header-only, std only.
//
//   std::string PlannerParams::validate() const
//   {
//     convoy_common::ParamErrors e;
//     e.check("follow_distance_m", follow_distance_m, convoy_common::Range::leftOpen(0.0, 50.0), "m");
//     e.check("capacity", capacity, convoy_common::Range::closed(16, 1000000), "crumbs");
//     return e.str();  // empty: valid; else every bad parameter, '; '-separated
//   }
//
// One error reads "follow_distance_m = -1 m: allowed (0, 50] m"; the unit is left out where a
// parameter has none. Every check runs, so a user sees all of their mistakes at once. The
// convention: validate() returns that string; whoever must refuse (a core class's constructor,
// a wrapper at start-up) throws std::invalid_argument with it.
//
// Unknown names: unknownNames() reports every given parameter name that is not a known one, with
// the nearest known name ("unknown parameter 'follow_distnace_m' (did you mean
// 'follow_distance_m'?)"), so that a misspelled YAML key is never silently ignored.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace convoy_common
{
/// An interval of allowed values: [lo, hi], (lo, hi], [lo, hi) or (lo, hi). Non-finite values are never in it.
struct Range
{
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;

  static Range closed(double lo, double hi) { return Range{ lo, hi, false, false }; }
  /// (lo, hi]: e.g. a distance that is divided by
  static Range leftOpen(double lo, double hi) { return Range{ lo, hi, true, false }; }
  /// [lo, hi)
  static Range rightOpen(double lo, double hi) { return Range{ lo, hi, false, true }; }
  static Range open(double lo, double hi) { return Range{ lo, hi, true, true }; }

  bool contains(double v) const
  {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }

  /// "(0, 50]"
  std::string str() const
  {
    std::ostringstream s;
    s.precision(12);
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};

/// "name = value unit: allowed what unit" (the unit left out when empty): the one error format.
inline std::string formatParamError(const std::string& name, const std::string& value, const std::string& unit,
                                    const std::string& allowed)
{
  const std::string u = unit.empty() ? "" : " " + unit;
  return name + " = " + value + u + ": allowed " + allowed + u;
}

/// Collects every invalid parameter of a struct; str() is empty when there was none.
class ParamErrors
{
public:
  /// A number (double, int, ...) that must lie in r; unit as written after values ("m", "1/s", "" for none).
  template <typename T>
  ParamErrors& check(const std::string& name, T value, const Range& r, const std::string& unit = "")
  {
    const double v = static_cast<double>(value);
    if (!r.contains(v))
    {
      std::ostringstream s;
      s.precision(12);
      s << value;
      add(formatParamError(name, s.str(), unit, r.str()));
    }
    return *this;
  }

  /// A name that must be one of `allowed` ("law = 'pid': allowed one of sliding_mode | path_frame_smc").
  ParamErrors& checkChoice(const std::string& name, const std::string& value, const std::vector<std::string>& allowed)
  {
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    {
      std::string list;
      for (const std::string& a : allowed)
        list += (list.empty() ? "" : " | ") + a;
      add(formatParamError(name, "'" + value + "'", "", "one of " + list));
    }
    return *this;
  }

  /// A rule that is not a range: ok false adds "name = value: allowed <rule>".
  ParamErrors& require(bool ok, const std::string& name, const std::string& value, const std::string& rule)
  {
    if (!ok)
      add(formatParamError(name, value, "", rule));
    return *this;
  }

  /// The errors of a nested struct's validate() (already in this format).
  ParamErrors& merge(const std::string& errors)
  {
    if (!errors.empty())
      add(errors);
    return *this;
  }

  /// As the visitor of a params struct's forEachParam: f(name, value, unit, range) checks the range,
  /// f(name, value, unit) (a flag or a name) has none to check.
  template <typename T>
  void operator()(const std::string& name, const T& value, const std::string& unit, const Range& r)
  {
    check(name, value, r, unit);
  }
  template <typename T>
  void operator()(const std::string& /*name*/, const T& /*value*/, const std::string& /*unit*/)
  {}

  bool ok() const { return text_.empty(); }
  /// Every error, "; "-separated; empty when valid.
  const std::string& str() const { return text_; }

private:
  void add(const std::string& e) { text_ += (text_.empty() ? "" : "; ") + e; }
  std::string text_;
};

/// Throws std::invalid_argument(context + ": " + errors) when errors is not empty.
inline void throwIfInvalid(const std::string& errors, const std::string& context)
{
  if (!errors.empty())
    throw std::invalid_argument(context + ": " + errors);
}

/// Edit distance (insertions, deletions, substitutions, adjacent transpositions count 1 each).
inline std::size_t editDistance(const std::string& a, const std::string& b)
{
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
  {
    for (std::size_t j = 1; j <= m; ++j)
    {
      const std::size_t sub = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      d[i][j] = std::min({ d[i - 1][j] + 1, d[i][j - 1] + 1, sub });
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

/// The known name nearest to `name` by edit distance (the first of equals); empty when known is empty.
inline std::string nearestName(const std::string& name, const std::vector<std::string>& known)
{
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const std::string& k : known)
  {
    const std::size_t d = editDistance(name, k);
    if (d < best_d)
    {
      best_d = d;
      best = k;
    }
  }
  return best;
}

/// "unknown parameter 'x' (did you mean 'y'?)" for every given name that is not known, '; '-separated;
/// empty when all are known.
inline std::string unknownNames(const std::vector<std::string>& given, const std::vector<std::string>& known)
{
  std::string out;
  for (const std::string& g : given)
  {
    if (std::find(known.begin(), known.end(), g) != known.end())
      continue;
    const std::string near = nearestName(g, known);
    out += (out.empty() ? "" : "; ") + std::string("unknown parameter '") + g + "'" +
           (near.empty() ? "" : " (did you mean '" + near + "'?)");
  }
  return out;
}

/// The names below namespace ns ("/follower0/planner"), relative to it: {"/follower0/planner/cutoff_hz",
/// "/follower0/odom_frame"} -> {"cutoff_hz"}. A nested name keeps its slashes ("group/key").
inline std::vector<std::string> namesUnder(const std::vector<std::string>& names, const std::string& ns)
{
  const std::string prefix = (!ns.empty() && ns.back() == '/') ? ns : ns + "/";
  std::vector<std::string> out;
  for (const std::string& n : names)
    if (n.size() > prefix.size() && n.compare(0, prefix.size(), prefix) == 0)
      out.push_back(n.substr(prefix.size()));
  return out;
}

}  // namespace convoy_common
