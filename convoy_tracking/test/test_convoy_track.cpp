// The offline tracker CLI (./convoy track): CSV header, one row per image, grey and colour files,
// bad usage.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#ifndef CONVOY_TRACK_EXE
#error "CONVOY_TRACK_EXE must name the convoy_track executable"
#endif

namespace
{
std::string tmpDir()
{
  char templ[] = "/tmp/convoy_track_test.XXXXXX";
  const char* d = mkdtemp(templ);
  return d ? d : "/tmp";
}

/// A BGR (or grey) image: a pink plate with a green border, centred at (cx, cy).
std::string writeImage(const std::string& dir, int k, double cx, double cy, bool grey)
{
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(110, 110, 110));
  cv::rectangle(img, cv::Point2d(cx - 40, cy - 30), cv::Point2d(cx + 40, cy + 30), cv::Scalar(60, 170, 30), cv::FILLED);
  cv::rectangle(img, cv::Point2d(cx - 30, cy - 20), cv::Point2d(cx + 30, cy + 20), cv::Scalar(140, 40, 230),
                cv::FILLED);
  if (grey)
  {
    // a bright plate on a dark ground: the colours above are all ~110 grey
    img = cv::Mat(240, 320, CV_8UC1, cv::Scalar(50));
    cv::rectangle(img, cv::Point2d(cx - 30, cy - 20), cv::Point2d(cx + 30, cy + 20), cv::Scalar(210), cv::FILLED);
  }
  const std::string path = dir + "/frame" + std::to_string(k) + ".png";
  cv::imwrite(path, img);
  return path;
}

std::vector<std::string> readLines(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}
}  // namespace

TEST(ConvoyTrack, WritesOneRowPerImage)
{
  const std::string dir = tmpDir();
  std::string cmd = std::string(CONVOY_TRACK_EXE) + " --roi 135,105,50,30 --out " + dir + "/out.csv";
  for (int k = 0; k < 4; ++k)
    cmd += " " + writeImage(dir, k, 160 + 2 * k, 120, false);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto lines = readLines(dir + "/out.csv");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "frame,status,area_px,xc_px,yc_px,l_px,h_px,phi_deg,iterations,time_ms");
  for (int k = 0; k < 4; ++k)
  {
    std::stringstream ss(lines[k + 1]);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');)
      f.push_back(x);
    ASSERT_EQ(f.size(), 10u) << lines[k + 1];
    EXPECT_EQ(f[0], std::to_string(k));
    EXPECT_EQ(f[1], "tracking") << lines[k + 1];
    // cv::rectangle fills from cx - 30 to cx + 30 inclusive: 61 x 41 px centred on cx
    EXPECT_NEAR(std::stod(f[3]), 160 + 2 * k, 0.5) << lines[k + 1];
    EXPECT_NEAR(std::stod(f[4]), 120, 0.5);
    EXPECT_NEAR(std::stod(f[2]), 61 * 41, 0.04 * 61 * 41);
  }
}

TEST(ConvoyTrack, GreyImagesInValueMode)
{
  const std::string dir = tmpDir();
  std::string cmd = std::string(CONVOY_TRACK_EXE) + " --mode value --roi 135,105,50,30 --out " + dir + "/grey.csv " +
                    writeImage(dir, 0, 160, 120, true) + " " + writeImage(dir, 1, 163, 121, true);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto lines = readLines(dir + "/grey.csv");
  ASSERT_EQ(lines.size(), 3u);
  for (int k = 1; k <= 2; ++k)
  {
    EXPECT_NE(lines[k].find(",tracking,"), std::string::npos) << lines[k];
    std::stringstream ss(lines[k]);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');)
      f.push_back(x);
    ASSERT_EQ(f.size(), 10u) << lines[k];
    EXPECT_NEAR(std::stod(f[2]), 61 * 41, 0.04 * 61 * 41) << lines[k];
    EXPECT_NEAR(std::stod(f[3]), k == 1 ? 160 : 163, 0.5) << lines[k];
  }
}

TEST(ConvoyTrack, BadUsageFailsClearly)
{
  const std::string exe = CONVOY_TRACK_EXE;
  EXPECT_NE(std::system((exe + " /nonexistent.png 2>/dev/null").c_str()), 0) << "--roi is required";
  EXPECT_NE(std::system((exe + " --roi 1,2,3 x.png 2>/dev/null").c_str()), 0) << "malformed --roi";
  EXPECT_NE(std::system((exe + " --roi 1,2,3,4 --mode rgb x.png 2>/dev/null").c_str()), 0) << "bad --mode";
  const std::string dir = tmpDir();
  const std::string img = writeImage(dir, 0, 160, 120, false);
  EXPECT_NE(std::system((exe + " --roi 300,200,100,100 " + img + " >/dev/null 2>&1").c_str()), 0)
      << "ROI outside the image";
  EXPECT_NE(std::system((exe + " --roi 10,10,0,5 " + img + " >/dev/null 2>&1").c_str()), 0) << "zero-area ROI";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
