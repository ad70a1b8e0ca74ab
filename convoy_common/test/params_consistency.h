// Test-only: the parameter-consistency checks every package's params_consistency_test runs. A params
// struct's forEachParam (convoy_common/validation.h's visitor form) is the one source of each default;
// these functions say where config/default.yaml or the dynamic_reconfigure .cfg disagree with it.
// Each returns "" when all agree, else one line per disagreement (so a gtest prints them all).
// Needs yaml-cpp and the .cfg's generated <Name>Config.h (dynamic_reconfigure); not product code.
#pragma once

#include <convoy_common/validation.h>
#include <yaml-cpp/yaml.h>

#include <boost/any.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace convoy_common
{
namespace testing
{
/// One parameter's default, as its params struct has it.
struct ParamDefault
{
  std::string name;
  std::string value;  ///< printed
  std::string unit;
  std::function<bool(const YAML::Node&)> equals_yaml;  ///< the YAML value (converted to the field's type) equals it
  std::function<bool(const boost::any&)> equals_any;   ///< a dynamic_reconfigure value equals it
  bool has_range = false;
  Range range;
};

/// The visitor that records every default of a forEachParam.
class DefaultsCollector
{
public:
  template <typename T>
  void operator()(const std::string& name, const T& value, const std::string& unit, const Range& r)
  {
    add(name, value, unit, &r);
  }
  template <typename T>
  void operator()(const std::string& name, const T& value, const std::string& unit)
  {
    add(name, value, unit, nullptr);
  }

  std::vector<ParamDefault> params;

private:
  template <typename T>
  void add(const std::string& name, const T& value, const std::string& unit, const Range* r)
  {
    ParamDefault d;
    d.name = name;
    d.unit = unit;
    std::ostringstream s;
    s.precision(12);
    s << std::boolalpha << value;
    d.value = s.str();
    d.equals_yaml = [value](const YAML::Node& y) {
      try
      {
        return y.IsScalar() && y.as<T>() == value;
      }
      catch (const YAML::Exception&)
      {
        return false;
      }
    };
    d.equals_any = [value](const boost::any& a) {
      if (a.type() == typeid(T))
        return boost::any_cast<T>(a) == value;
      return false;
    };
    if (r)
    {
      d.has_range = true;
      d.range = *r;
    }
    params.push_back(d);
  }
};

/// Every default of a params struct, in forEachParam's order (a copy: forEachParam takes references).
template <typename Params>
std::vector<ParamDefault> defaultsOf(Params p)
{
  DefaultsCollector c;
  p.forEachParam(c);
  return c.params;
}

inline std::string yamlScalar(const YAML::Node& n)
{
  return n.IsScalar() ? n.Scalar() : "(not a scalar)";
}

/// The YAML map `yaml` must hold every parameter with its struct default, and nothing else but `also_known`.
inline std::string yamlMismatches(const YAML::Node& yaml, const std::vector<ParamDefault>& params,
                                  const std::vector<std::string>& also_known = {})
{
  std::ostringstream out;
  std::vector<std::string> known = also_known;
  for (const ParamDefault& d : params)
  {
    known.push_back(d.name);
    const YAML::Node v = yaml[d.name];
    if (!v)
      out << d.name << ": missing from the YAML (the struct's default is " << d.value << ")\n";
    else if (!d.equals_yaml(v))
      out << d.name << ": the YAML says " << yamlScalar(v) << ", the struct's default is " << d.value << "\n";
  }
  std::vector<std::string> keys;
  for (const auto& kv : yaml)
    keys.push_back(kv.first.as<std::string>());
  const std::string unknown = unknownNames(keys, known);
  if (!unknown.empty())
    out << "the YAML has keys no struct reads: " << unknown << "\n";
  return out.str();
}

/// Every parameter of the .cfg (Config: its generated class) must be a struct parameter with the same
/// default, and the .cfg's [min, max] must hold the struct's whole range (else dynamic_reconfigure would
/// clamp a value validate() accepts).
template <typename Config>
std::string cfgMismatches(const std::vector<ParamDefault>& params)
{
  std::ostringstream out;
  const Config& def = Config::__getDefault__();
  const Config& mn = Config::__getMin__();
  const Config& mx = Config::__getMax__();
  for (const auto& desc : Config::__getParamDescriptions__())
  {
    const auto it = std::find_if(params.begin(), params.end(),
                                 [&](const ParamDefault& d) { return d.name == desc->name; });
    if (it == params.end())
    {
      out << desc->name << ": in the .cfg but no struct parameter of that name\n";
      continue;
    }
    boost::any v;
    desc->getValue(def, v);
    if (!it->equals_any(v))
      out << desc->name << ": the .cfg's default differs from the struct's " << it->value << "\n";
    if (it->has_range && v.type() == typeid(double))
    {
      boost::any lo, hi;
      desc->getValue(mn, lo);
      desc->getValue(mx, hi);
      if (boost::any_cast<double>(lo) > it->range.lo || boost::any_cast<double>(hi) < it->range.hi)
        out << desc->name << ": the .cfg's range [" << boost::any_cast<double>(lo) << ", "
            << boost::any_cast<double>(hi) << "] is narrower than the struct's " << it->range.str() << "\n";
    }
  }
  return out.str();
}

/// The markdown table of docs/parameters.md for these parameters: | name | default | unit | allowed |.
inline std::string markdownTable(const std::vector<ParamDefault>& params)
{
  std::ostringstream out;
  out << "| parameter | default | unit | allowed |\n|---|---|---|---|\n";
  for (const ParamDefault& d : params)
  {
    out << "| `" << d.name << "` | " << d.value << " | " << d.unit << " | " << (d.has_range ? d.range.str() : "")
        << " |\n";
  }
  return out.str();
}

/// The text of `path` between the lines "<!-- params:NAME -->" and "<!-- /params:NAME -->" (without them).
inline std::string docsSection(const std::string& path, const std::string& name)
{
  std::ifstream in(path);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line))
  {
    if (line == "<!-- /params:" + name + " -->")
      return out;
    if (inside)
      out += line + "\n";
    if (line == "<!-- params:" + name + " -->")
      inside = true;
  }
  return "(no section params:" + name + " in " + path + ")";
}

/// Every name that appears more than once ("" when none): two fields read from one key.
inline std::string duplicateNames(const std::vector<ParamDefault>& params)
{
  std::string out;
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i + 1; j < params.size(); ++j)
      if (params[i].name == params[j].name)
        out += params[i].name + " ";
  return out;
}

/// Sets every ranged parameter of a Params out of range at once (NaN; an integer to its type's max, so that
/// a range bounded by another field still excludes it) and returns the names validate() does not report
/// ("" when it reports every one).
template <typename Params>
std::string unreportedRangedParams()
{
  Params p;
  p.forEachParam([](const std::string&, auto& field, const std::string&, auto&&... range) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (sizeof...(range) == 1 && std::is_floating_point<T>::value)
      field = std::numeric_limits<T>::quiet_NaN();
    else if constexpr (sizeof...(range) == 1 && std::is_integral<T>::value)
      field = std::numeric_limits<T>::max();
  });
  const std::string errors = p.validate();
  std::string missing;
  for (const ParamDefault& d : defaultsOf(Params()))
    if (d.has_range && errors.find(d.name + " = ") == std::string::npos)
      missing += d.name + " ";
  return missing;
}

/// "" when docs/parameters.md's section `name` is the table of `params`, else what it should read.
inline std::string docsTableMismatch(const std::string& doc, const std::string& name,
                                     const std::vector<ParamDefault>& params)
{
  const std::string table = markdownTable(params);
  if (docsSection(doc, name) == table)
    return "";
  return doc + " between <!-- params:" + name + " --> and <!-- /params:" + name + " --> should read:\n" + table;
}

}  // namespace testing
}  // namespace convoy_common
