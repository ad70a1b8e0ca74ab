// convoy_track: the snake over image files (./convoy track ...).
//   convoy_track --roi X,Y,W,H [--mode hsv|hue|value] [--out FILE.csv] IMAGE...
// Images are read with OpenCV (any format it reads; grey, colour or with alpha; 16-bit is scaled to
// 8-bit), in the order given. The colour model is learned from the ROI of the first image. One CSV
// row per image: frame,status,area_px,xc_px,yc_px,l_px,h_px,phi_deg,iterations,time_ms
// (time_ms: the snake core's time for that frame, not file reading). Exit status 2 on bad usage.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "convoy_tracking/image_view.h"
#include "convoy_tracking/snake.h"

using namespace convoy_tracking;

namespace
{
int usage(const std::string& why)
{
  std::cerr << "convoy_track: " << why << "\n"
            << "usage: convoy_track --roi X,Y,W,H [--mode hsv|hue|value] [--out FILE.csv] IMAGE...\n";
  return 2;
}

bool parseRoi(const std::string& s, Roi* roi)
{
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    try
    {
      size_t used = 0;
      v.push_back(std::stoi(item, &used));
      if (used != item.size())
        return false;
    }
    catch (...)
    {
      return false;
    }
  }
  if (v.size() != 4)
    return false;
  *roi = Roi{ v[0], v[1], v[2], v[3] };
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  Roi roi;
  bool have_roi = false;
  SnakeParams params;
  std::string out_path;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--roi" && i + 1 < argc)
    {
      if (!parseRoi(argv[++i], &roi))
        return usage(std::string("bad --roi '") + argv[i] + "' (want X,Y,W,H in px)");
      have_roi = true;
    }
    else if (a == "--mode" && i + 1 < argc)
    {
      if (!parseColourMode(argv[++i], &params.mode))
        return usage(std::string("bad --mode '") + argv[i] + "' (hsv, hue or value)");
    }
    else if (a == "--out" && i + 1 < argc)
      out_path = argv[++i];
    else if (a == "-h" || a == "--help")
      return usage("help");
    else if (!a.empty() && a[0] == '-')
      return usage("unknown option '" + a + "'");
    else
      files.push_back(a);
  }
  if (!have_roi)
    return usage("--roi is required");
  if (files.empty())
    return usage("no images given");

  std::ofstream file;
  if (!out_path.empty())
  {
    file.open(out_path);
    if (!file)
      return usage("cannot write '" + out_path + "'");
  }
  std::ostream& out = out_path.empty() ? std::cout : file;
  out << "frame,status,area_px,xc_px,yc_px,l_px,h_px,phi_deg,iterations,time_ms\n";

  Snake snake(params);
  ImageView view;
  int failures = 0;
  for (size_t k = 0; k < files.size(); ++k)
  {
    cv::Mat m = cv::imread(files[k], cv::IMREAD_UNCHANGED);
    SnakeResult r;
    bool ok = !m.empty();
    if (!ok)
      std::cerr << "convoy_track: cannot read image '" << files[k] << "'\n";
    if (ok && m.depth() != CV_8U)
      m.convertTo(m, CV_8U, m.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    if (ok)
    {
      const std::string enc = m.channels() == 1   ? "mono8"
                              : m.channels() == 3 ? "bgr8"
                              : m.channels() == 4 ? "bgra8"
                                                  : "";
      ok = view.set(m.data, m.step * m.rows, m.cols, m.rows, m.step, enc);
      if (!ok)
        std::cerr << "convoy_track: '" << files[k] << "': " << view.error() << "\n";
    }
    if (ok && k == 0)
    {
      std::string err;
      if (!snake.initFromRoi(view, roi, &err))
      {
        std::cerr << "convoy_track: --roi on '" << files[0] << "': " << err << "\n";
        return 2;
      }
    }
    r = ok ? snake.track(view) : snake.reportBadImage();
    if (!ok)
      ++failures;
    const bool tracking = r.status == SnakeStatus::Tracking;
    char line[512];
    std::snprintf(line, sizeof(line), "%zu,%s,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.4f\n", k,
                  tracking ? "tracking" : "lost", tracking ? r.moments.m00 : NAN, tracking ? r.moments.xc : NAN,
                  tracking ? r.moments.yc : NAN, tracking ? r.moments.l : NAN, tracking ? r.moments.h : NAN,
                  tracking ? r.moments.phi * 180.0 / M_PI : NAN, r.iterations, r.time_ms);
    out << line;
  }
  return failures > 0 ? 1 : 0;
}
