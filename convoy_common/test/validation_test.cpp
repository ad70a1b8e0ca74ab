// convoy_common/validation.h: the one error format, all errors at once, unknown names.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "convoy_common/validation.h"

using convoy_common::ParamErrors;
using convoy_common::Range;

TEST(Range, BoundsOpenAndClosedAndNonFinite)
{
  EXPECT_TRUE(Range::closed(0, 1).contains(0.0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_FALSE(Range::leftOpen(0, 1).contains(0.0));
  EXPECT_TRUE(Range::leftOpen(0, 1).contains(1.0));
  EXPECT_TRUE(Range::rightOpen(0, 1).contains(0.0));
  EXPECT_FALSE(Range::rightOpen(0, 1).contains(1.0));
  EXPECT_FALSE(Range::open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::open(0, 1).contains(1.0));
  EXPECT_TRUE(Range::open(0, 1).contains(0.5));
  EXPECT_FALSE(Range::closed(0, 1).contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(Range::closed(-1e300, 1e300).contains(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(Range::leftOpen(0, 50).str(), "(0, 50]");
  EXPECT_EQ(Range::rightOpen(0, 1).str(), "[0, 1)");
}

TEST(ParamErrors, OneFormatNamingParameterValueUnitAndRange)
{
  ParamErrors e;
  e.check("follow_distance_m", -1.0, Range::leftOpen(0, 50), "m");
  EXPECT_EQ(e.str(), "follow_distance_m = -1 m: allowed (0, 50] m");
  ParamErrors u;
  u.check("capacity", 3, Range::closed(16, 1000000));
  EXPECT_EQ(u.str(), "capacity = 3: allowed [16, 1000000]") << "no unit: none written";
}

TEST(ParamErrors, ReportsEveryErrorAtOnceAndNothingWhenValid)
{
  ParamErrors ok;
  ok.check("a", 1.0, Range::closed(0, 2), "s").check("b", 5, Range::closed(1, 10));
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.str(), "");

  ParamErrors e;
  e.check("a", 3.0, Range::closed(0, 2), "s")
      .check("b", 5, Range::closed(1, 10))
      .check("c", std::nan(""), Range::closed(0, 1), "Hz")
      .checkChoice("law", "pid", { "sliding_mode", "pursuit" })
      .require(false, "odom_frame", "'/odom'", "a tf2 frame name (non-empty, no leading '/')");
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.str(),
            "a = 3 s: allowed [0, 2] s; c = nan Hz: allowed [0, 1] Hz; law = 'pid': allowed one of sliding_mode | "
            "pursuit; odom_frame = '/odom': allowed a tf2 frame name (non-empty, no leading '/')");
}

TEST(ParamErrors, MergeAndThrow)
{
  ParamErrors e;
  e.merge("").merge("x = 2: allowed [0, 1]");
  EXPECT_EQ(e.str(), "x = 2: allowed [0, 1]");
  EXPECT_NO_THROW(convoy_common::throwIfInvalid("", "planner"));
  try
  {
    convoy_common::throwIfInvalid(e.str(), "planner");
    ADD_FAILURE() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& ex)
  {
    EXPECT_EQ(std::string(ex.what()), "planner: x = 2: allowed [0, 1]");
  }
}

TEST(UnknownNames, NamesTheKeyAndTheNearestKnownOne)
{
  const std::vector<std::string> known = { "follow_distance_m", "forget_distance_m", "cutoff_hz" };
  EXPECT_EQ(convoy_common::editDistance("follow_distnace_m", "follow_distance_m"), 1u) << "a transposition";
  EXPECT_EQ(convoy_common::editDistance("abc", ""), 3u);
  EXPECT_EQ(convoy_common::nearestName("forget_distanse_m", known), "forget_distance_m");
  EXPECT_EQ(convoy_common::unknownNames({ "cutoff_hz", "follow_distance_m" }, known), "");
  EXPECT_EQ(convoy_common::unknownNames({ "follow_distnace_m", "cutoff_hz", "cutof" }, known),
            "unknown parameter 'follow_distnace_m' (did you mean 'follow_distance_m'?); unknown parameter 'cutof' "
            "(did you mean 'cutoff_hz'?)");
  EXPECT_EQ(convoy_common::unknownNames({ "x" }, {}), "unknown parameter 'x'");
}

TEST(UnknownNames, NamesUnderANamespace)
{
  const std::vector<std::string> all = { "/follower0/planner/cutoff_hz", "/follower0/planner/group/key",
                                         "/follower0/planner", "/follower0/plannerx/a", "/follower0/odom_frame" };
  EXPECT_EQ(convoy_common::namesUnder(all, "/follower0/planner"),
            (std::vector<std::string>{ "cutoff_hz", "group/key" }));
  EXPECT_EQ(convoy_common::namesUnder(all, "/follower0/planner/"),
            (std::vector<std::string>{ "cutoff_hz", "group/key" }));
}

namespace
{
struct TwoParams
{
  double d = 2.0;
  bool flag = true;
  template <typename F>
  void forEachParam(F&& f)
  {
    f("d", d, "m", Range::closed(0, 1));
    f("flag", flag, "");
  }
};
}  // namespace

TEST(ParamErrors, AsTheVisitorOfAParamsStruct)
{
  TwoParams p;
  ParamErrors e;
  p.forEachParam(e);
  EXPECT_EQ(e.str(), "d = 2 m: allowed [0, 1] m");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
