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

  bool has(const std::string& key) const
  {
    return static_cast<bool>(node_[key]);
  }

  YAML::Node get(const std::string& key)
  {
    seen_.insert(key);
    return node_[key];
  }

  std::string keyPath(const std::string& key) const
  {
    return join(path_, key);
  }
  const std::string& path() const
  {
    return path_;
  }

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
    {
    }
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
    s.length_m = r.requiredNumber("straight", [](double v) { return v != 0.0; }, "!= 0 (m; negative reverses)");
    s.speed_mps = r.requiredNumber("speed", positive, "> 0 (m/s)");
  }
  else if (r.has("arc"))
  {
    s.kind = PathSegment::Kind::Arc;
    s.angle_rad = r.requiredNumber("arc", [](double v) { return v != 0.0; }, "!= 0 (rad, + turns left)");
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
  f.controller = r.string("controller", f.controller);
  f.follows = r.string("follows", f.follows);
  if (r.has("odometry"))
  {
    MapReader o(r.get("odometry"), r.keyPath("odometry"));
    const auto small = [](double v) { return std::abs(v) < 0.5; };
    f.odometry.wheel_radius_error_right =
        o.number("wheel_radius_error_right", 0.0, small, "in (-0.5, 0.5) (relative)");
    f.odometry.wheel_radius_error_left =
        o.number("wheel_radius_error_left", 0.0, small, "in (-0.5, 0.5) (relative)");
    f.odometry.slip_noise = o.number("slip_noise", 0.0, [](double v) { return v >= 0.0 && v < 1.0; },
                                     "in [0, 1) (relative std)");
    o.finish();
  }
  r.finish();
  return f;
}

Camera readCamera(const YAML::Node& n, const std::string& path)
{
  MapReader r(n, path);
  Camera c;
  c.width = r.integer("width", c.width, [](int v) { return v > 0; }, "> 0 (px)");
  c.height = r.integer("height", c.height, [](int v) { return v > 0; }, "> 0 (px)");
  c.rate_hz = r.number("rate_hz", c.rate_hz, positive, "> 0 (Hz)");
  c.fx = r.number("fx", c.fx, positive, "> 0 (px)");
  c.fy = r.number("fy", c.fy, positive, "> 0 (px)");
  const double w = c.width, h = c.height;
  c.cx = r.number("cx", c.cx, [w](double v) { return v == -1.0 || (v >= 0.0 && v <= w); },
                  "-1 (image centre) or in [0, width] (px)");
  c.cy = r.number("cy", c.cy, [h](double v) { return v == -1.0 || (v >= 0.0 && v <= h); },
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
  r.finish();
  return c;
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

Scenario readScenario(const YAML::Node& root)
{
  if (!root || root.IsNull())
    throw ScenarioError("(top level): the scenario is empty");
  MapReader r(root, "");
  Scenario s;
  s.name = r.string("name", s.name);
  s.duration_s = r.number("duration_s", s.duration_s, positive, "> 0 (s)");
  if (r.has("rate_factor") && r.get("rate_factor").IsScalar() && r.get("rate_factor").Scalar() == "max")
    s.rate_factor = std::numeric_limits<double>::infinity();
  else
    s.rate_factor = r.number("rate_factor", s.rate_factor, [](double v) { return v > 0.0 && v <= 1000.0; },
                             "in (0, 1000] (sim time / wall time) or max");
  s.lockstep = r.boolean("lockstep", s.lockstep);
  if (std::isinf(s.rate_factor) && !s.lockstep)
    fail("rate_factor", "max needs lockstep: true (a free-running world is paced by the wall clock)");
  s.pipeline_latency_s = r.number("pipeline_latency_s", s.pipeline_latency_s,
                                  [](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1] (s)");
  s.seed = r.integer("seed", s.seed);

  if (!r.has("leader"))
    fail("leader", "missing (required)");
  s.leader = readLeader(r.get("leader"), "leader");

  if (!r.has("followers"))
    fail("followers", "missing (required)");
  s.followers = readList<Follower>(r, "followers", [](const YAML::Node& n, const std::string& p, std::size_t i) {
    return readFollower(n, p, i);
  });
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
    s.camera = readCamera(r.get("camera"), "camera");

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
      fail(indexed("lighting", i) + ".t", "times must increase strictly, got " + fmt(s.lighting[i].t_s) +
                                              " after " + fmt(s.lighting[i - 1].t_s));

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
    s.background.distractors = b.integer("distractors", s.background.distractors,
                                         [](int v) { return v >= 0 && v <= 100; }, "in [0, 100]");
    b.finish();
  }
  r.finish();
  return s;
}

Scenario parseNode(const std::function<YAML::Node()>& load)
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
    return readScenario(root);
  }
  catch (const YAML::Exception& e)  // anything the readers did not anticipate still names itself
  {
    throw ScenarioError(printable("(yaml): " + std::string(e.what())));
  }
}

}  // namespace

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

Scenario parseScenario(const std::string& yaml_text)
{
  return parseNode([&] { return YAML::Load(yaml_text); });
}

Scenario loadScenario(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw ScenarioError("(file): cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  Scenario s = parseScenario(ss.str());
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
