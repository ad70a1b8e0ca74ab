// gtest of the scenario_check CLI: exit 0 on a good file, exit 2 with one line naming the key on a bad one.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace
{
struct Result
{
  int status = -1;
  std::string out;
};

Result run(const std::string& args)
{
  Result r;
  const std::string cmd = std::string(SCENARIO_CHECK_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p)
    return r;
  char buf[512];
  while (fgets(buf, sizeof buf, p))
    r.out += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
}  // namespace

TEST(ScenarioCheck, GoodFileExitsZero)
{
  const Result r = run(CONVOY_SCENARIOS_DIR "/circle_2p75.yaml");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("circle_2p75"), std::string::npos) << r.out;
}

TEST(ScenarioCheck, JsonListsTheFollowers)
{
  const Result r = run(CONVOY_SCENARIOS_DIR "/circle_2p75.yaml --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"name\": \"follower0\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"duration_s\": "), std::string::npos) << r.out;
}

TEST(ScenarioCheck, BadFileExitsTwoWithOneLine)
{
  const Result r = run(CONVOY_SCENARIO_TEST_DIR "/scenario_bad_radius.yaml");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("leader.path[0].radius: must be > 0, got -2"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "exactly one line: " << r.out;
}

TEST(ScenarioCheck, MissingFileAndUsageExitTwo)
{
  EXPECT_EQ(run("/nonexistent/x.yaml").status, 2);
  EXPECT_EQ(run("").status, 2);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
