// convoy_tracking/TestImagePublisherNodelet (test and benchmark helper): publishes images of an
// upright target plate (pink 0.09 x 0.06 m with a 0.015 m green border, on grey) at ~depth_m /
// ~lateral_m in front of an 835.235 px pinhole camera, 640x480, `camera/camera_info`, and
// `~published_address` (std_msgs/UInt64MultiArray [stamp ns, address of the message's pixel buffer])
// for the zero-copy test.
//
// Parameters: ~rate_hz (30), ~depth_m (1.0), ~lateral_m (0.0), ~sway_m (0: still; else the plate
// moves laterally by +-sway_m, one cycle every ~cycle_frames frames), ~noise_std (grey levels, 0;
// a fixed-seed pseudo-random pattern), ~encoding (rgba8, bgra8, rgb8, bgr8, mono8, yuv422 (UYVY),
// yuv422_yuy2 (YUYV); rgba8_padded = rgba8 with 64 padding bytes per row; anything else is sent
// with the rgba8 bytes under that name: bad input), ~row_padding_bytes (extra bytes per row, 0),
// ~camera_info: calibrated (K of the 835.235 px camera) | placeholder (what Debian's
// image_publisher sends without a camera_info_url: fx = fy = 1, principal point at the image centre)
// | nan | none (no CameraInfo published). (~nan_camera_info: true is the old spelling of nan.)
//
// The frames are rendered once at start-up (the cycle); each tick copies one into a new message and
// publishes it as a shared pointer (intra-process subscribers get this very buffer).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/UInt64MultiArray.h>

#include "convoy_tracking/image_encode.h"
#include "convoy_tracking/image_view.h"

namespace convoy_tracking
{
namespace
{
constexpr int kWidth = 640, kHeight = 480;
constexpr double kFocal = 835.235, kCx = 320.0, kCy = 240.0;

double overlap(double a0, double a1, double b0, double b1)
{
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

std::uint8_t clamp8(double v)
{
  return static_cast<std::uint8_t>(std::lround(std::min(255.0, std::max(0.0, v))));
}

}  // namespace

class TestImagePublisherNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    double rate = 30.0, sway = 0.0, noise = 0.0;
    int cycle = 60, padding = 0;
    bool nan_info = false;
    pnh.param("rate_hz", rate, rate);
    pnh.param("depth_m", depth_, depth_);
    pnh.param("lateral_m", lateral_, lateral_);
    pnh.param("sway_m", sway, sway);
    pnh.param("cycle_frames", cycle, cycle);
    pnh.param("noise_std", noise, noise);
    pnh.param("encoding", encoding_, encoding_);
    pnh.param("row_padding_bytes", padding, padding);
    pnh.param("camera_info", camera_info_, camera_info_);
    pnh.param("nan_camera_info", nan_info, nan_info);
    if (nan_info)
      camera_info_ = "nan";
    if (encoding_ == "rgba8_padded")
    {
      encoding_ = "rgba8";
      padding = 64;
    }
    if (!(depth_ > 0.1) || padding < 0 || cycle < 1 ||
        (camera_info_ != "calibrated" && camera_info_ != "placeholder" && camera_info_ != "nan" &&
         camera_info_ != "none"))
      throw std::invalid_argument(
          "TestImagePublisherNodelet: need depth_m > 0.1, row_padding_bytes >= 0, "
          "cycle_frames >= 1, camera_info calibrated|placeholder|nan|none");
    std::string ns = nh.getNamespace();
    while (!ns.empty() && ns.front() == '/')
      ns.erase(0, 1);
    pnh.param("frame_id", frame_id_, (ns.empty() ? std::string() : ns + "/") + "camera_optical_frame");
    const int n = sway == 0.0 ? 1 : cycle;
    for (int k = 0; k < n; ++k)
      frames_.push_back(encode(render(lateral_ + sway * std::sin(2 * M_PI * k / n), noise, k), padding));
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    if (camera_info_ != "none")
      info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
    address_pub_ = pnh.advertise<std_msgs::UInt64MultiArray>("published_address", 100);
    timer_ = nh.createTimer(ros::Duration(1.0 / std::max(1.0, rate)), &TestImagePublisherNodelet::tick, this);
  }

  /// rgba8 frame of the plate centred at lateral offset `lateral` (m), exact pixel coverage.
  std::vector<std::uint8_t> render(double lateral, double noise, int frame) const
  {
    std::vector<std::uint8_t> rgba(static_cast<size_t>(kWidth) * kHeight * 4);
    const double u0 = kCx + kFocal * lateral / depth_;
    const double pw = kFocal * 0.09 / depth_, ph = kFocal * 0.06 / depth_, bw = kFocal * 0.015 / depth_;
    std::uint32_t state = 2463534242u + static_cast<std::uint32_t>(frame) * 2654435761u;
    auto rnd = [&]() {  // xorshift32, uniform in [-1, 1): a fixed pattern per frame
      state ^= state << 13;
      state ^= state >> 17;
      state ^= state << 5;
      return static_cast<double>(state) / 2147483648.0 - 1.0;
    };
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
      {
        const double in = overlap(x - 0.5, x + 0.5, u0 - pw / 2, u0 + pw / 2) *
                          overlap(y - 0.5, y + 0.5, kCy - ph / 2, kCy + ph / 2);
        const double out = overlap(x - 0.5, x + 0.5, u0 - pw / 2 - bw, u0 + pw / 2 + bw) *
                           overlap(y - 0.5, y + 0.5, kCy - ph / 2 - bw, kCy + ph / 2 + bw);
        const double grey = 1.0 - out, green = out - in;
        std::uint8_t* p = &rgba[(static_cast<size_t>(y) * kWidth + x) * 4];
        // uniform noise of std `noise` (uniform on [-a, a] has std a / sqrt(3))
        const double a = noise * std::sqrt(3.0);
        p[0] = clamp8(grey * 110 + green * 30 + in * 230 + (noise > 0 ? a * rnd() : 0.0));
        p[1] = clamp8(grey * 110 + green * 170 + in * 40 + (noise > 0 ? a * rnd() : 0.0));
        p[2] = clamp8(grey * 110 + green * 60 + in * 140 + (noise > 0 ? a * rnd() : 0.0));
        p[3] = 255;
      }
    return rgba;
  }

  struct Frame
  {
    std::vector<std::uint8_t> data;
    std::uint32_t step = 0;
  };

  /// The rgba8 frame in ~encoding (encodeRgba8), rows padded by `padding` bytes; an encoding the
  /// tracker does not read gets the rgba8 bytes under that name (bad input for the tests).
  Frame encode(const std::vector<std::uint8_t>& rgba, int padding) const
  {
    Frame f;
    std::size_t step = 0;
    if (ImageView::bytesPerPixel(encoding_) > 0)
      f.data = encodeRgba8(rgba.data(), kWidth, kHeight, kWidth * 4, encoding_, padding, &step);
    else
      f.data = encodeRgba8(rgba.data(), kWidth, kHeight, kWidth * 4, "rgba8", padding, &step);
    if (f.data.empty())
      throw std::invalid_argument("TestImagePublisherNodelet: cannot encode the frame as '" + encoding_ + "'");
    f.step = static_cast<std::uint32_t>(step);
    return f;
  }

  void tick(const ros::TimerEvent&)
  {
    const Frame& f = frames_[next_++ % frames_.size()];
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = ros::Time::now();
    img->header.frame_id = frame_id_;
    img->width = kWidth;
    img->height = kHeight;
    img->encoding = encoding_;
    img->step = f.step;
    img->data = f.data;
    std_msgs::UInt64MultiArrayPtr a(new std_msgs::UInt64MultiArray);
    a->data = { img->header.stamp.toNSec(), reinterpret_cast<std::uint64_t>(img->data.data()) };
    image_pub_.publish(img);  // by shared pointer: no copy for subscribers in this manager
    address_pub_.publish(a);
    if (camera_info_ == "none")
      return;
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
    info->header = img->header;
    info->width = kWidth;
    info->height = kHeight;
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    double f_px = kFocal, cx = kCx, cy = kCy;
    if (camera_info_ == "nan")
      f_px = std::numeric_limits<double>::quiet_NaN();
    else if (camera_info_ == "placeholder")
    {
      // image_publisher (image_pipeline 1.17) without camera_info_url: K = [1 0 w/2; 0 1 h/2; 0 0 1]
      f_px = 1.0;
      cx = kWidth / 2;
      cy = kHeight / 2;
    }
    info->K = { f_px, 0, cx, 0, f_px, cy, 0, 0, 1 };
    info->R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    info->P = { f_px, 0, cx, 0, 0, f_px, cy, 0, 0, 0, 1, 0 };
    info_pub_.publish(info);
  }

  ros::Publisher image_pub_, info_pub_, address_pub_;
  ros::Timer timer_;
  double depth_ = 1.0, lateral_ = 0.0;
  std::string camera_info_ = "calibrated";
  std::string frame_id_;
  std::string encoding_ = "rgba8";
  std::vector<Frame> frames_;
  size_t next_ = 0;
};
}  // namespace convoy_tracking
PLUGINLIB_EXPORT_CLASS(convoy_tracking::TestImagePublisherNodelet, nodelet::Nodelet)
