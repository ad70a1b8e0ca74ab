// Scenario file parser and validator (docs/scenarios.md documents every key).
// Every error names the key path ("leader.path[2].radius: must be > 0, got -1").
#include "convoy_sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

namespace convoy_sim
{
namespace
{
std::string fmt(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string join(const std::string& path, const std::string& key)
{
  return path.empty() ? key : path + "." + key;
}

std::string indexed(const std::string& path, std::size_t i)
{
  return path + "[" + std::to_string(i) + "]";
}

/// "must be > 0, got -1 (m)" from the range "> 0 (m)": the unit goes after the value.
std::string outOfRange(const std::string& range, const std::string& got)
{
  const auto paren = range.rfind(" (");
  if (paren == std::string::npos || range.back() != ')')
    return "must be " + range + ", got " + got;
  return "must be " + range.substr(0, paren) + ", got " + got + range.substr(paren);
}

/// Control characters (a NUL in a key ends what() early) shown as \xNN, so the message stays whole.
std::string printable(const std::string& s)
{
  std::string out;
  for (const char c : s)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
    {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    }
    else
      out += c;
  }
  return out;
}

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
  throw ScenarioError(printable((path.empty() ? std::string("(top level)") : path) + ": " + what));
}

/// A YAML map being read: every key read is remembered, finish() rejects the rest.
class MapReader
{
public:
  MapReader(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path))
  {
    if (!node_.IsMap())
      fail(path_, "must be a map of keys");
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node get(const std::string& key)
  {
    seen_.insert(key);
    return node_[key];
  }

  std::string keyPath(const std::string& key) const { return join(path_, key); }
  const std::string& path() const { return path_; }

  double number(const std::string& key, double def, const std::function<bool(double)>& ok = nullptr,
                const char* range = nullptr)
  {
    const YAML::Node n = get(key);
    if (!n)
      return def;
    const double v = toNumber(n, keyPath(key));
    if (ok && !ok(v))
      fail(keyPath(key), outOfRange(range, fmt(v)));
    return v;
  }

  double requiredNumber(const std::string& key, const std::function<bool(double)>& ok = nullptr,
                        const char* range = nullptr)
  {
    if (!has(key))
      fail(keyPath(key), "missing (required)");
    return number(key, 0.0, ok, range);
  }

  int integer(const std::string& key, int def, const std::function<bool(int)>& ok = nullptr,
              const char* range = nullptr)
  {
    const YAML::Node n = get(key);
    if (!n)
      return def;
    const std::string p = keyPath(key);
    if (!n.IsScalar())
      fail(p, "must be an integer");
    int v = 0;
    try
    {
      v = n.as<int>();
    }
    catch (const YAML::Exception&)
    {
      fail(p, "must be an integer, got '" + n.Scalar() + "'");
    }
    if (ok && !ok(v))
      fail(p, outOfRange(range, std::to_string(v)));
    return v;
  }

  std::string string(const std::string& key, const std::string& def)
  {
    const YAML::Node n = get(key);
    if (!n)
      return def;
    if (!n.IsScalar())
      fail(keyPath(key), "must be a string");
    return n.Scalar();
  }

  bool boolean(const std::string& key, bool def)
  {
    const YAML::Node n = get(key);
    if (!n)
      return def;
    try
    {
      if (n.IsScalar())
        return n.as<bool>();
    }
    catch (const YAML::Exception&)
    {}
    fail(keyPath(key), "must be true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
  }

  /// Rejects any key that was not read.
  void finish() const
  {
    for (const auto& kv : node_)
    {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (!seen_.count(key))
        fail(join(path_, key), "unknown key");
    }
  }

  static double toNumber(const YAML::Node& n, const std::string& path)
  {
    if (!n.IsScalar())
      fail(path, "must be a number");
    double v = 0.0;
    try
    {
      v = n.as<double>();
    }
    catch (const YAML::Exception&)
    {
      fail(path, "must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v))
      fail(path, "must be a finite number, got " + n.Scalar());
    return v;
  }

private:
  YAML::Node node_;
  std::string path_;
  std::set<std::string> seen_;
};

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };

Pose2D readPose(const YAML::Node& n, const std::string& path, const Pose2D& def)
{
  MapReader r(n, path);
  Pose2D p;
  p.x = r.number("x", def.x);
  p.y = r.number("y", def.y);
  p.yaw = r.number("yaw", def.yaw);
  r.finish();
  return p;
}

void readColour(MapReader& parent, const std::string& key, int out[3])
{
  const YAML::Node n = parent.get(key);
  if (!n)
    return;
  const std::string p = parent.keyPath(key);
  if (!n.IsSequence() || n.size() != 3)
    fail(p, "must be a list of 3 integers [r, g, b] in 0..255");
  for (std::size_t i = 0; i < 3; ++i)
  {
    const std::string pi = indexed(p, i);
    int v = 0;
    try
    {
      v = n[i].as<int>();
    }
    catch (const YAML::Exception&)
    {
      fail(pi, "must be an integer in 0..255");
    }
    if (v < 0 || v > 255)
      fail(pi, "must be in 0..255, got " + std::to_string(v));
    out[i] = v;
  }
}

PathSegment readSegment(const YAML::Node& n, const std::string& path)
{
  MapReader r(n, path);
  const int kinds = int(r.has("straight")) + int(r.has("arc")) + int(r.has("stop"));
  if (kinds != 1)
    fail(path, "must have exactly one of 'straight', 'arc', 'stop'");
  PathSegment s;
  if (r.has("straight"))
  {
    s.kind = PathSegment::Kind::Straight;
    s.length_m = r.requiredNumber(
        "straight", [](double v) { return v != 0.0; }, "!= 0 (m; negative reverses)");
    s.speed_mps = r.requiredNumber("speed", positive, "> 0 (m/s)");
  }
  else if (r.has("arc"))
  {
    s.kind = PathSegment::Kind::Arc;
    s.angle_rad = r.requiredNumber(
        "arc", [](double v) { return v != 0.0; }, "!= 0 (rad, + turns left)");
    s.radius_m = r.requiredNumber("radius", positive, "> 0 (m)");
    s.speed_mps = r.requiredNumber("speed", positive, "> 0 (m/s)");
  }
  else
  {
    s.kind = PathSegment::Kind::Stop;
    s.duration_s = r.requiredNumber("stop", non_negative, ">= 0 (s)");
  }
  r.finish();
  return s;
}

Leader readLeader(const YAML::Node& n, const std::string& path)
{
  MapReader r(n, path);
  Leader l;
  if (r.has("start"))
    l.start = readPose(r.get("start"), r.keyPath("start"), l.start);
  l.mode = r.string("mode", l.mode);
  if (l.mode != "path" && l.mode != "cmd_vel")
    fail(r.keyPath("mode"), "must be 'path' or 'cmd_vel', got '" + l.mode + "'");
  if (r.has("path"))
  {
    const YAML::Node p = r.get("path");
    const std::string pp = r.keyPath("path");
    if (!p.IsSequence())
      fail(pp, "must be a list of {straight|arc|stop} segments");
    for (std::size_t i = 0; i < p.size(); ++i)
      l.path.push_back(readSegment(p[i], indexed(pp, i)));
  }
  if (l.mode == "cmd_vel" && !l.path.empty())
    fail(r.keyPath("path"), "must be empty when leader.mode is 'cmd_vel'");
  l.accel_mps2 = r.number(
      "accel", l.accel_mps2, [](double v) { return v >= 0.0 && v <= 100.0; },
      "in [0, 100] (m/s^2; 0: the world's leader_accel_mps2)");
  if (r.has("target"))
  {
    MapReader t(r.get("target"), r.keyPath("target"));
    l.target.width_m = t.number("width", l.target.width_m, positive, "> 0 (m)");
    l.target.height_m = t.number("height", l.target.height_m, positive, "> 0 (m)");
    l.target.border_m = t.number("border", l.target.border_m, non_negative, ">= 0 (m)");
    readColour(t, "colour", l.target.colour);
    readColour(t, "border_colour", l.target.border_colour);
    t.finish();
  }
  r.finish();
  return l;
}

bool validRosName(const std::string& s)
{
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])))
    return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      return false;
  return true;
}

Follower readFollower(const YAML::Node& n, const std::string& path, std::size_t index)
{
  MapReader r(n, path);
  Follower f;
  f.name = r.string("name", "follower" + std::to_string(index));
  if (!validRosName(f.name))
    fail(r.keyPath("name"), "must be a plain ROS name ([A-Za-z][A-Za-z0-9_]*), got '" + f.name + "'");
  if (f.name == "leader" || f.name == "world")
    fail(r.keyPath("name"), "'" + f.name + "' is reserved");
  if (r.has("start"))
    f.start = readPose(r.get("start"), r.keyPath("start"), f.start);
  f.follow_distance_m = r.number("follow_distance", f.follow_distance_m, positive, "> 0 (m)");
  f.forget_distance_m = r.number("forget_distance", f.forget_distance_m, positive, "> 0 (m)");
  f.time_headway_s = r.number(
      "time_headway", f.time_headway_s, [](double v) { return v >= 0.0 && v <= 10.0; },
      "in [0, 10] (s; 0: constant distance)");
  f.controller = r.string("controller", f.controller);
  f.follows = r.string("follows", f.follows);
  if (r.has("odometry"))
  {
    MapReader o(r.get("odometry"), r.keyPath("odometry"));
    const auto small = [](double v) { return std::abs(v) < 0.5; };
    f.odometry.wheel_radius_error_right = o.number("wheel_radius_error_right", 0.0, small, "in (-0.5, 0.5) (relative)");
    f.odometry.wheel_radius_error_left = o.number("wheel_radius_error_left", 0.0, small, "in (-0.5, 0.5) (relative)");
    f.odometry.slip_noise = o.number(
        "slip_noise", 0.0, [](double v) { return v >= 0.0 && v < 1.0; }, "in [0, 1) (relative std)");
    o.finish();
  }
  r.finish();
  return f;
}

Camera readCamera(const YAML::Node& n, const std::string& path, const Camera& def)
{
  MapReader r(n, path);
  Camera c = def;
  c.width = r.integer(
      "width", c.width, [](int v) { return v > 0; }, "> 0 (px)");
  c.height = r.integer(
      "height", c.height, [](int v) { return v > 0; }, "> 0 (px)");
  c.rate_hz = r.number("rate_hz", c.rate_hz, positive, "> 0 (Hz)");
  c.fx = r.number("fx", c.fx, positive, "> 0 (px)");
  c.fy = r.number("fy", c.fy, positive, "> 0 (px)");
  const double w = c.width, h = c.height;
  c.cx = r.number(
      "cx", c.cx, [w](double v) { return v == -1.0 || (v >= 0.0 && v <= w); },
      "-1 (image centre) or in [0, width] (px)");
  c.cy = r.number(
      "cy", c.cy, [h](double v) { return v == -1.0 || (v >= 0.0 && v <= h); },
      "-1 (image centre) or in [0, height] (px)");
  c.noise_std = r.number("noise_std", c.noise_std, non_negative, ">= 0 (grey levels)");
  if (r.has("mount"))
  {
    MapReader m(r.get("mount"), r.keyPath("mount"));
    c.mount_x = m.number("x", c.mount_x);
    c.mount_y = m.number("y", c.mount_y);
    c.mount_z = m.number("z", c.mount_z, positive, "> 0 (m above the ground)");
    m.finish();
  }
  if (r.has("pan"))
  {
    MapReader m(r.get("pan"), r.keyPath("pan"));
    c.pan.enabled = m.boolean("enabled", c.pan.enabled);
    c.pan.limit_deg = m.number(
        "limit_deg", c.pan.limit_deg, [](double v) { return v > 0.0 && v <= 180.0; }, "in (0, 180] (deg)");
    c.pan.max_rate_dps = m.number("max_rate_dps", c.pan.max_rate_dps, positive, "> 0 (deg/s)");
    m.finish();
  }
  r.finish();
  return c;
}

/// `sensing:` over the profile's values `def` (docs/sensing.md).
Sensing readSensing(const YAML::Node& n, const std::string& path, const Sensing& def)
{
  MapReader r(n, path);
  Sensing s = def;
  const auto in = [](double lo, double hi) { return [lo, hi](double v) { return v >= lo && v <= hi; }; };
  s.exposure_s = r.number("exposure_s", s.exposure_s, in(0.0, 0.1), "in [0, 0.1] (s)");
  s.latency_s = r.number("latency_s", s.latency_s, in(0.0, 0.5), "in [0, 0.5] (s)");
  s.stamp_jitter_s = r.number("stamp_jitter_s", s.stamp_jitter_s, in(0.0, 0.5), "in [0, 0.5] (s)");
  if (r.has("vibration"))
  {
    MapReader v(r.get("vibration"), r.keyPath("vibration"));
    Vibration& x = s.vibration;
    x.idle_roll_deg = v.number("idle_roll_deg", x.idle_roll_deg, in(0.0, 10.0), "in [0, 10] (deg)");
    x.idle_pitch_deg = v.number("idle_pitch_deg", x.idle_pitch_deg, in(0.0, 10.0), "in [0, 10] (deg)");
    x.idle_yaw_deg = v.number("idle_yaw_deg", x.idle_yaw_deg, in(0.0, 10.0), "in [0, 10] (deg)");
    x.idle_height_m = v.number("idle_height_m", x.idle_height_m, in(0.0, 0.05), "in [0, 0.05] (m)");
    x.roll_deg_per_mps = v.number("roll_deg_per_mps", x.roll_deg_per_mps, in(0.0, 10.0), "in [0, 10] (deg per m/s)");
    x.pitch_deg_per_mps = v.number("pitch_deg_per_mps", x.pitch_deg_per_mps, in(0.0, 10.0), "in [0, 10] (deg per m/s)");
    x.yaw_deg_per_mps = v.number("yaw_deg_per_mps", x.yaw_deg_per_mps, in(0.0, 10.0), "in [0, 10] (deg per m/s)");
    x.height_m_per_mps = v.number("height_m_per_mps", x.height_m_per_mps, in(0.0, 0.05), "in [0, 0.05] (m per m/s)");
    x.band_low_hz = v.number("band_low_hz", x.band_low_hz, in(0.01, 200.0), "in [0.01, 200] (Hz)");
    x.band_high_hz = v.number("band_high_hz", x.band_high_hz, in(0.01, 200.0), "in [0.01, 200] (Hz)");
    if (x.band_high_hz < x.band_low_hz)
      fail(v.keyPath("band_high_hz"),
           "must be >= band_low_hz (" + fmt(x.band_low_hz) + "), got " + fmt(x.band_high_hz));
    v.finish();
  }
  if (r.has("distortion"))
  {
    MapReader d(r.get("distortion"), r.keyPath("distortion"));
    Distortion& x = s.distortion;
    x.k1 = d.number("k1", x.k1, in(-1.0, 1.0), "in [-1, 1]");
    x.k2 = d.number("k2", x.k2, in(-1.0, 1.0), "in [-1, 1]");
    x.p1 = d.number("p1", x.p1, in(-0.1, 0.1), "in [-0.1, 0.1]");
    x.p2 = d.number("p2", x.p2, in(-0.1, 0.1), "in [-0.1, 0.1]");
    x.k3 = d.number("k3", x.k3, in(-1.0, 1.0), "in [-1, 1]");
    d.finish();
  }
  s.shot_noise = r.number("shot_noise", s.shot_noise, in(0.0, 10.0), "in [0, 10] (DN per photo-electron)");
  if (r.has("auto_exposure"))
  {
    MapReader a(r.get("auto_exposure"), r.keyPath("auto_exposure"));
    AutoExposure& x = s.auto_exposure;
    x.target_level = a.number("target_level", x.target_level, in(0.0, 255.0), "in [0, 255] (grey levels; 0: off)");
    x.time_constant_s = a.number("time_constant_s", x.time_constant_s, in(1e-3, 60.0), "in [0.001, 60] (s)");
    x.min_gain = a.number("min_gain", x.min_gain, in(0.01, 64.0), "in [0.01, 64]");
    x.max_gain = a.number("max_gain", x.max_gain, in(0.01, 64.0), "in [0.01, 64]");
    if (x.max_gain < x.min_gain)
      fail(a.keyPath("max_gain"), "must be >= min_gain (" + fmt(x.min_gain) + "), got " + fmt(x.max_gain));
    a.finish();
  }
  if (r.has("white_balance"))
  {
    MapReader w(r.get("white_balance"), r.keyPath("white_balance"));
    WhiteBalance& x = s.white_balance;
    x.red_gain = w.number("red_gain", x.red_gain, in(0.25, 4.0), "in [0.25, 4] (relative to green)");
    x.blue_gain = w.number("blue_gain", x.blue_gain, in(0.25, 4.0), "in [0.25, 4] (relative to green)");
    x.awb_time_constant_s = w.number("awb_time_constant_s", x.awb_time_constant_s, in(0.0, 600.0),
                                     "in [0, 600] (s; 0: no automatic white balance)");
    w.finish();
  }
  s.defocus_px = r.number("defocus_px", s.defocus_px, in(0.0, 8.0), "in [0, 8] (px)");
  s.analog_bandwidth_px = r.number("analog_bandwidth_px", s.analog_bandwidth_px, in(0.0, 8.0), "in [0, 8] (px)");
  s.jpeg_quality = r.integer(
      "jpeg_quality", s.jpeg_quality, [](int v) { return v >= 0 && v <= 100; }, "in [0, 100] (0: no compression)");
  if (r.has("plate"))
  {
    MapReader p(r.get("plate"), r.keyPath("plate"));
    PlateImperfection& x = s.plate;
    x.tilt_pitch_deg = p.number("tilt_pitch_deg", x.tilt_pitch_deg, in(-20.0, 20.0), "in [-20, 20] (deg)");
    x.tilt_roll_deg = p.number("tilt_roll_deg", x.tilt_roll_deg, in(-20.0, 20.0), "in [-20, 20] (deg)");
    x.glare_strength = p.number("glare_strength", x.glare_strength, in(0.0, 1000.0), "in [0, 1000] (grey levels)");
    x.glare_exponent = p.number("glare_exponent", x.glare_exponent, in(1.0, 10000.0), "in [1, 10000]");
    x.glare_distance_m = p.number("glare_distance_m", x.glare_distance_m, in(0.01, 1000.0), "in [0.01, 1000] (m)");
    if (p.has("lamp"))
    {
      MapReader l(p.get("lamp"), p.keyPath("lamp"));
      x.lamp_x = l.number("x", x.lamp_x);
      x.lamp_y = l.number("y", x.lamp_y);
      x.lamp_z = l.number("z", x.lamp_z, positive, "> 0 (m above the ground)");
      l.finish();
    }
    p.finish();
  }
  r.finish();
  if (s.stamp_jitter_s > s.latency_s)
    fail(join(path, "stamp_jitter_s"), "must be <= latency_s (" + fmt(s.latency_s) +
                                           " s: the stamp never precedes the exposure), got " + fmt(s.stamp_jitter_s));
  return s;
}

template <typename T, typename F>
std::vector<T> readList(MapReader& parent, const std::string& key, F readItem)
{
  std::vector<T> out;
  const YAML::Node n = parent.get(key);
  if (!n || n.IsNull())
    return out;
  const std::string p = parent.keyPath(key);
  if (!n.IsSequence())
    fail(p, "must be a list");
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(readItem(n[i], indexed(p, i), i));
  return out;
}

Scenario readScenario(const YAML::Node& root, const std::string& realism_override)
{
  if (!root || root.IsNull())
    throw ScenarioError("(top level): the scenario is empty");
  MapReader r(root, "");
  Scenario s;
  // the profile first: it sets the defaults of camera.noise_std and of every sensing key
  const std::string realism = r.string("realism", realismName(kDefaultRealism));
  s.realism = realism_override.empty() ? parseRealism(realism) : parseRealism(realism_override, "realism (override)");
  s.sensing = sensingProfile(s.realism);
  s.camera = cameraProfile(s.realism);
  s.name = r.string("name", s.name);
  s.duration_s = r.number("duration_s", s.duration_s, positive, "> 0 (s)");
  if (r.has("rate_factor") && r.get("rate_factor").IsScalar() && r.get("rate_factor").Scalar() == "max")
    s.rate_factor = std::numeric_limits<double>::infinity();
  else
    s.rate_factor = r.number(
        "rate_factor", s.rate_factor, [](double v) { return v > 0.0 && v <= 1000.0; },
        "in (0, 1000] (sim time / wall time) or max");
  s.lockstep = r.boolean("lockstep", s.lockstep);
  if (std::isinf(s.rate_factor) && !s.lockstep)
    fail("rate_factor", "max needs lockstep: true (a free-running world is paced by the wall clock)");
  s.pipeline_latency_s = r.number(
      "pipeline_latency_s", s.pipeline_latency_s, [](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1] (s)");
  s.seed = r.integer("seed", s.seed);

  if (!r.has("leader"))
    fail("leader", "missing (required)");
  s.leader = readLeader(r.get("leader"), "leader");

  if (!r.has("followers"))
    fail("followers", "missing (required)");
  s.followers = readList<Follower>(
      r, "followers", [](const YAML::Node& n, const std::string& p, std::size_t i) { return readFollower(n, p, i); });
  if (s.followers.empty())
    fail("followers", "must list at least one follower");
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.followers.size(); ++i)
  {
    const Follower& f = s.followers[i];
    if (f.follows != "leader" && names.count(f.follows) == 0)
      fail(indexed("followers", i) + ".follows",
           "must be 'leader' or the name of a follower listed before this one, got '" + f.follows + "'");
    if (!names.insert(f.name).second)
      fail(indexed("followers", i) + ".name", "duplicate follower name '" + f.name + "'");
  }

  if (r.has("camera"))
    s.camera = readCamera(r.get("camera"), "camera", s.camera);
  if (r.has("sensing"))
    s.sensing = readSensing(r.get("sensing"), "sensing", s.sensing);
  if (s.sensing.exposure_s > 1.0 / s.camera.rate_hz)
    fail("sensing.exposure_s", "must be <= one frame period, 1 / camera.rate_hz = " + fmt(1.0 / s.camera.rate_hz) +
                                   " s, got " + fmt(s.sensing.exposure_s));

  s.lighting = readList<LightingKey>(r, "lighting", [](const YAML::Node& n, const std::string& p, std::size_t) {
    MapReader k(n, p);
    LightingKey key;
    key.t_s = k.requiredNumber("t", non_negative, ">= 0 (s)");
    key.gain = k.requiredNumber("gain", non_negative, ">= 0");
    k.finish();
    return key;
  });
  for (std::size_t i = 1; i < s.lighting.size(); ++i)
    if (!(s.lighting[i].t_s > s.lighting[i - 1].t_s))
      fail(indexed("lighting", i) + ".t",
           "times must increase strictly, got " + fmt(s.lighting[i].t_s) + " after " + fmt(s.lighting[i - 1].t_s));

  s.obstacles = readList<Obstacle>(r, "obstacles", [](const YAML::Node& n, const std::string& p, std::size_t) {
    MapReader o(n, p);
    Obstacle b;
    b.x = o.requiredNumber("x");
    b.y = o.requiredNumber("y");
    b.yaw = o.number("yaw", b.yaw);
    b.size_x = o.number("size_x", b.size_x, positive, "> 0 (m)");
    b.size_y = o.number("size_y", b.size_y, positive, "> 0 (m)");
    b.height = o.number("height", b.height, positive, "> 0 (m)");
    o.finish();
    return b;
  });

  if (r.has("target_jitter"))
  {
    MapReader j(r.get("target_jitter"), "target_jitter");
    const auto angle = [](double v) { return v >= 0.0 && v < 45.0; };
    s.target_jitter.roll_deg = j.number("roll_deg", 0.0, angle, "in [0, 45) (deg)");
    s.target_jitter.pitch_deg = j.number("pitch_deg", 0.0, angle, "in [0, 45) (deg)");
    s.target_jitter.yaw_deg = j.number("yaw_deg", 0.0, angle, "in [0, 45) (deg)");
    s.target_jitter.period_s = j.number("period_s", s.target_jitter.period_s, positive, "> 0 (s)");
    j.finish();
  }
  if (r.has("background"))
  {
    MapReader b(r.get("background"), "background");
    s.background.texture = b.boolean("texture", s.background.texture);
    s.background.distractors = b.integer(
        "distractors", s.background.distractors, [](int v) { return v >= 0 && v <= 100; }, "in [0, 100]");
    b.finish();
  }
  r.finish();
  return s;
}

Scenario parseNode(const std::function<YAML::Node()>& load, const std::string& realism_override)
{
  YAML::Node root;
  try
  {
    root = load();
  }
  catch (const YAML::Exception& e)
  {
    throw ScenarioError(printable("(yaml): " + std::string(e.what())));
  }
  try
  {
    return readScenario(root, realism_override);
  }
  catch (const YAML::Exception& e)  // anything the readers did not anticipate still names itself
  {
    throw ScenarioError(printable("(yaml): " + std::string(e.what())));
  }
}

}  // namespace

Realism parseRealism(const std::string& name, const std::string& key)
{
  if (name == "clean")
    return Realism::Clean;
  if (name == "thesis_hardware")
    return Realism::ThesisHardware;
  throw ScenarioError(key + ": must be 'clean' or 'thesis_hardware', got '" + name + "'");
}

std::string realismName(Realism r)
{
  return r == Realism::Clean ? "clean" : "thesis_hardware";
}

// The thesis_hardware profile: a 2007 lab robot's camera (an analog 640x480 camera on a PTU through a
// frame grabber, thesis Sec 2.2), calibrated so that the breadcrumbs of a standing target 1.5 m
// ahead scatter with a std of 1.5-2 cm (the thesis: ~1.7 cm, its 3 sigma = 5 cm uniqueness radius,
// Sec 4.2) and those of the 0-80 deg yaw study with 2-3 cm (Fig 3.10: 2.5 cm). docs/sensing.md has
// each value's reason and each effect's share (./convoy bench sensing).
Sensing sensingProfile(Realism r)
{
  Sensing s;  // clean: the ideal camera
  if (r == Realism::Clean)
    return s;
  s.exposure_s = 0.010;  // 10 ms: with the mount jitter a 15 ms exposure smeared the 80 deg plate (9 px wide) away
  // the pan-tilt unit's hold jitter at rest: the largest single contributor (docs/sensing.md), and
  // with the exposure it also blurs; 1-6 Hz (a slow servo loop, the mount's sway)
  s.vibration.idle_yaw_deg = 0.7;
  s.vibration.idle_pitch_deg = 0.3;
  s.vibration.band_low_hz = 1.0;
  s.vibration.band_high_hz = 6.0;
  s.vibration.roll_deg_per_mps = 0.3;
  s.vibration.pitch_deg_per_mps = 0.5;
  s.vibration.yaw_deg_per_mps = 0.2;
  s.vibration.height_m_per_mps = 0.002;
  s.latency_s = 0.04;
  s.stamp_jitter_s = 0.005;
  s.distortion.k1 = -0.15;
  s.distortion.k2 = 0.08;
  s.distortion.p1 = 0.0005;
  s.distortion.p2 = -0.0003;
  s.shot_noise = 0.05;
  s.auto_exposure.target_level = 110.0;
  s.white_balance.red_gain = 1.05;
  s.white_balance.blue_gain = 0.93;
  s.defocus_px = 0.8;
  s.analog_bandwidth_px = 0.6;
  s.plate.tilt_pitch_deg = 2.0;
  s.plate.tilt_roll_deg = 1.0;
  s.plate.glare_strength = 40.0;
  s.plate.glare_exponent = 30.0;
  return s;
}

const std::vector<std::string>& sensingEffects()
{
  static const std::vector<std::string> names{ "motion_blur", "mount_jitter",     "vibration",     "latency",
                                               "distortion",  "sensor_noise",     "auto_exposure", "white_balance",
                                               "defocus",     "analog_bandwidth", "jpeg",          "plate_tilt",
                                               "glare" };
  return names;
}

void keepOnlyEffect(Scenario* s, Realism profile, const std::string& effect)
{
  const Sensing full = sensingProfile(profile);
  Sensing x = sensingProfile(Realism::Clean);
  s->camera.noise_std = cameraProfile(Realism::Clean).noise_std;
  if (effect == "motion_blur")
    x.exposure_s = full.exposure_s;
  else if (effect == "mount_jitter")
  {
    x.vibration.idle_roll_deg = full.vibration.idle_roll_deg;
    x.vibration.idle_pitch_deg = full.vibration.idle_pitch_deg;
    x.vibration.idle_yaw_deg = full.vibration.idle_yaw_deg;
    x.vibration.idle_height_m = full.vibration.idle_height_m;
    x.vibration.band_low_hz = full.vibration.band_low_hz;
    x.vibration.band_high_hz = full.vibration.band_high_hz;
  }
  else if (effect == "vibration")
  {
    x.vibration = full.vibration;
    x.vibration.idle_roll_deg = x.vibration.idle_pitch_deg = x.vibration.idle_yaw_deg = 0.0;
    x.vibration.idle_height_m = 0.0;
  }
  else if (effect == "latency")
  {
    x.latency_s = full.latency_s;
    x.stamp_jitter_s = full.stamp_jitter_s;
  }
  else if (effect == "distortion")
    x.distortion = full.distortion;
  else if (effect == "sensor_noise")
  {
    x.shot_noise = full.shot_noise;
    s->camera.noise_std = cameraProfile(profile).noise_std;
  }
  else if (effect == "auto_exposure")
    x.auto_exposure = full.auto_exposure;
  else if (effect == "white_balance")
    x.white_balance = full.white_balance;
  else if (effect == "defocus")
    x.defocus_px = full.defocus_px;
  else if (effect == "analog_bandwidth")
    x.analog_bandwidth_px = full.analog_bandwidth_px;
  else if (effect == "jpeg")
    x.jpeg_quality = full.jpeg_quality > 0 ? full.jpeg_quality : kOptionalJpegQuality;
  else if (effect == "plate_tilt")
  {
    x.plate.tilt_pitch_deg = full.plate.tilt_pitch_deg;
    x.plate.tilt_roll_deg = full.plate.tilt_roll_deg;
  }
  else if (effect == "glare")
  {
    x.plate.glare_strength = full.plate.glare_strength;
    x.plate.glare_exponent = full.plate.glare_exponent;
    x.plate.glare_distance_m = full.plate.glare_distance_m;
    x.plate.lamp_x = full.plate.lamp_x;
    x.plate.lamp_y = full.plate.lamp_y;
    x.plate.lamp_z = full.plate.lamp_z;
  }
  else
  {
    std::string known;
    for (const auto& n : sensingEffects())
      known += (known.empty() ? "" : ", ") + n;
    throw ScenarioError("effect '" + effect + "' is not one of " + known);
  }
  s->sensing = x;
  s->realism = Realism::Clean;
}

Camera cameraProfile(Realism r)
{
  // both profiles: the first renderer's camera. The read noise is camera.noise_std in both (the
  // scenario files set it); thesis_hardware adds shot noise and the auto-exposure's gain to it.
  (void)r;
  return Camera();
}

double Scenario::lightingGain(double t_s) const
{
  if (lighting.empty())
    return 1.0;
  if (t_s <= lighting.front().t_s)
    return lighting.front().gain;
  if (t_s >= lighting.back().t_s)
    return lighting.back().gain;
  for (std::size_t i = 1; i < lighting.size(); ++i)
  {
    const LightingKey& a = lighting[i - 1];
    const LightingKey& b = lighting[i];
    if (t_s <= b.t_s)
      return a.gain + (b.gain - a.gain) * (t_s - a.t_s) / (b.t_s - a.t_s);
  }
  return lighting.back().gain;
}

Scenario parseScenario(const std::string& yaml_text, const std::string& realism_override)
{
  return parseNode([&] { return YAML::Load(yaml_text); }, realism_override);
}

Scenario loadScenario(const std::string& path, const std::string& realism_override)
{
  std::ifstream in(path);
  if (!in)
    throw ScenarioError("(file): cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  Scenario s = parseScenario(ss.str(), realism_override);
  if (s.name.empty())
  {
    // default name: the file's stem
    std::string stem = path.substr(path.find_last_of('/') + 1);
    const auto dot = stem.find_last_of('.');
    s.name = dot == std::string::npos ? stem : stem.substr(0, dot);
  }
  return s;
}

}  // namespace convoy_sim
