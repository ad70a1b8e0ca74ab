// convoy_tracking/TestImagePublisherNodelet (test helper): publishes rgba8 images of an upright
// target plate (pink 0.09 x 0.06 m with a 0.015 m green border, on grey) at ~depth_m / ~lateral_m in
// front of an 835.235 px pinhole camera, `camera/camera_info`, and `~published_address`
// (std_msgs/UInt64MultiArray [stamp ns, address of the message's pixel buffer]) for the zero-copy test.
// Each image is published as a shared pointer (intra-process subscribers get this very buffer).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/UInt64MultiArray.h>

namespace convoy_tracking
{
class TestImagePublisherNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    double rate = 30.0;
    pnh.param("rate_hz", rate, rate);
    pnh.param("depth_m", depth_, depth_);
    pnh.param("lateral_m", lateral_, lateral_);
    pnh.param("nan_camera_info", nan_info_, nan_info_);
    // rgba8 (default), bgr8, mono8, rgba8_padded (step 4 w + 64), or anything else (sent as is: bad input)
    pnh.param("encoding", encoding_, encoding_);
    std::string ns = nh.getNamespace();
    while (!ns.empty() && ns.front() == '/')
      ns.erase(0, 1);
    pnh.param("frame_id", frame_id_, (ns.empty() ? std::string() : ns + "/") + "camera_optical_frame");
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
    address_pub_ = pnh.advertise<std_msgs::UInt64MultiArray>("published_address", 100);
    timer_ = nh.createTimer(ros::Duration(1.0 / std::max(1.0, rate)), &TestImagePublisherNodelet::tick, this);
  }

  static double overlap(double a0, double a1, double b0, double b1)
  {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  }

  void tick(const ros::TimerEvent&)
  {
    const int w = 640, h = 480;
    const double f = 835.235, cx = 320.0, cy = 240.0;
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = ros::Time::now();
    img->header.frame_id = frame_id_;
    img->width = w;
    img->height = h;
    img->encoding = "rgba8";
    img->step = w * 4;
    img->data.resize(static_cast<size_t>(w) * h * 4);
    const double u0 = cx + f * lateral_ / depth_;
    const double pw = f * 0.09 / depth_, ph = f * 0.06 / depth_, bw = f * 0.015 / depth_;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        // exact coverage of the axis-aligned inner plate and the outer border rectangle
        const double in = overlap(x - 0.5, x + 0.5, u0 - pw / 2, u0 + pw / 2) *
                          overlap(y - 0.5, y + 0.5, cy - ph / 2, cy + ph / 2);
        const double out = overlap(x - 0.5, x + 0.5, u0 - pw / 2 - bw, u0 + pw / 2 + bw) *
                           overlap(y - 0.5, y + 0.5, cy - ph / 2 - bw, cy + ph / 2 + bw);
        const double grey = 1.0 - out, green = out - in;
        std::uint8_t* p = &img->data[(static_cast<size_t>(y) * w + x) * 4];
        p[0] = static_cast<std::uint8_t>(std::lround(grey * 110 + green * 30 + in * 230));
        p[1] = static_cast<std::uint8_t>(std::lround(grey * 110 + green * 170 + in * 40));
        p[2] = static_cast<std::uint8_t>(std::lround(grey * 110 + green * 60 + in * 140));
        p[3] = 255;
      }
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
    info->header = img->header;
    info->width = w;
    info->height = h;
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    const double fk = nan_info_ ? std::numeric_limits<double>::quiet_NaN() : f;
    info->K = { fk, 0, cx, 0, fk, cy, 0, 0, 1 };
    info->R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    info->P = { fk, 0, cx, 0, 0, fk, cy, 0, 0, 0, 1, 0 };
    convert(*img);
    std_msgs::UInt64MultiArrayPtr a(new std_msgs::UInt64MultiArray);
    a->data = { img->header.stamp.toNSec(), reinterpret_cast<std::uint64_t>(img->data.data()) };
    image_pub_.publish(img);  // by shared pointer: no copy for subscribers in this manager
    info_pub_.publish(info);
    address_pub_.publish(a);
  }

  /// Re-encodes the rgba8 image in place as ~encoding.
  void convert(sensor_msgs::Image& img) const
  {
    if (encoding_ == "rgba8")
      return;
    const int w = img.width, h = img.height;
    std::vector<std::uint8_t> src;
    src.swap(img.data);
    if (encoding_ == "bgr8" || encoding_ == "mono8")
    {
      const int c = encoding_ == "bgr8" ? 3 : 1;
      img.step = w * c;
      img.data.resize(static_cast<size_t>(img.step) * h);
      for (int i = 0; i < w * h; ++i)
      {
        const std::uint8_t* p = &src[4 * i];
        if (c == 3)
        {
          img.data[3 * i] = p[2];
          img.data[3 * i + 1] = p[1];
          img.data[3 * i + 2] = p[0];
        }
        else
          img.data[i] = static_cast<std::uint8_t>((p[0] + p[1] + p[2]) / 3);
      }
      img.encoding = encoding_;
      return;
    }
    if (encoding_ == "rgba8_padded")
    {
      img.step = w * 4 + 64;
      img.data.assign(static_cast<size_t>(img.step) * h, 0);
      for (int y = 0; y < h; ++y)
        std::copy(src.begin() + y * w * 4, src.begin() + (y + 1) * w * 4, img.data.begin() + y * img.step);
      return;
    }
    img.data.swap(src);
    img.encoding = encoding_;  // unknown to the tracker: must be rejected, not crash it
  }

  ros::Publisher image_pub_, info_pub_, address_pub_;
  ros::Timer timer_;
  double depth_ = 1.0, lateral_ = 0.0;
  bool nan_info_ = false;
  std::string frame_id_;
  std::string encoding_ = "rgba8";
};
}  // namespace convoy_tracking
PLUGINLIB_EXPORT_CLASS(convoy_tracking::TestImagePublisherNodelet, nodelet::Nodelet)
