#include "perception_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "kestrel/runtime/convert.hpp"
#include "sensor_msgs/msg/PointField.h"

namespace kestrel::perception::msgs {
namespace {

using sensor_msgs::msg::PointField;
namespace PF = sensor_msgs::msg::PointField_Constants;

// Larger images than this are not a depth camera's (and would overflow int arithmetic).
constexpr std::uint32_t kMaxImageSide = 16384;

std::array<double, 9> row_major(const Eigen::Matrix3d& m) {
  std::array<double, 9> a{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[3 * r + c] = m(r, c);
  return a;
}

PointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(1);
  return f;
}

}  // namespace

std::string depth_encoding_problem(const sensor_msgs::msg::Image& image) {
  std::ostringstream why;
  if (image.encoding() != "16UC1" && image.encoding() != "mono16") {
    why << "encoding '" << image.encoding() << "', expected 16UC1 (depth in mm)";
  } else if (image.is_bigendian() != 0) {
    why << "big-endian depth image";
  } else if (image.step() % 2 != 0) {
    why << "odd step " << image.step() << " for a 16-bit image";
  }
  return why.str();
}

std::optional<PinholeCamera> to_camera(const sensor_msgs::msg::CameraInfo& info, std::string* why) {
  const std::array<double, 9>& k = info.k();
  std::ostringstream os;
  if (info.width() == 0 || info.height() == 0 || info.width() > kMaxImageSide || info.height() > kMaxImageSide) {
    os << "camera_info size " << info.width() << "x" << info.height() << " is not usable";
  } else if (!(std::isfinite(k[0]) && std::isfinite(k[4]) && k[0] > 0.0 && k[4] > 0.0)) {
    os << "camera_info focal lengths fx " << k[0] << ", fy " << k[4] << " are not finite and positive";
  } else if (!(std::isfinite(k[2]) && std::isfinite(k[5]))) {
    os << "camera_info principal point (" << k[2] << ", " << k[5] << ") is not finite";
  } else {
    PinholeCamera c;
    c.width = static_cast<int>(info.width());
    c.height = static_cast<int>(info.height());
    c.fx = k[0];
    c.fy = k[4];
    c.cx = k[2];
    c.cy = k[5];
    return c;
  }
  if (why != nullptr) *why = os.str();
  return std::nullopt;
}

StampedPose to_pose(const nav_msgs::msg::Odometry& odometry) {
  StampedPose p;
  p.stamp_s = runtime::to_seconds(odometry.header().stamp());
  p.position = runtime::from_msg(odometry.pose().pose().position());
  // Not normalised here: the pose buffer judges the norm (off by > 1 %: invalid).
  const geometry_msgs::msg::Quaternion& q = odometry.pose().pose().orientation();
  p.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  return p;
}

double max_ray_length_m(const PinholeCamera& c, double max_depth_m) {
  // Samples are taken at integer pixel coordinates (pixel centres), 0 .. width-1, 0 .. height-1.
  const double du = std::max(std::abs(0.0 - c.cx), std::abs(c.width - 1.0 - c.cx)) / c.fx;
  const double dv = std::max(std::abs(0.0 - c.cy), std::abs(c.height - 1.0 - c.cy)) / c.fy;
  return max_depth_m * std::sqrt(1.0 + du * du + dv * dv);
}

void to_msg(const Scan& scan, std::int64_t stamp_ns, double max_range_m, kestrel_msgs::msg::Scan* msg) {
  msg->header().stamp(runtime::to_time_msg(stamp_ns));
  msg->header().frame_id(kWorldFrame);
  msg->frame_index(scan.frame_index);
  msg->sensor_origin(runtime::to_point(scan.sensor_origin));
  msg->max_range_m(static_cast<float>(max_range_m));
  sensor_msgs::msg::PointCloud2& c = msg->cloud();
  c.header(msg->header());
  c.height(1);
  c.width(static_cast<std::uint32_t>(scan.points.size()));
  if (c.fields().size() != 4) {
    c.fields() = {field("x", 0, PF::FLOAT32), field("y", 4, PF::FLOAT32), field("z", 8, PF::FLOAT32),
                  field("class", 12, PF::UINT8)};
  }
  c.is_bigendian(false);
  c.point_step(13);
  c.row_step(13 * c.width());
  c.is_dense(true);  // the library sends only finite points
  std::vector<std::uint8_t>& data = c.data();
  data.resize(13 * scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    std::memcpy(&data[13 * i], scan.points[i].data(), 12);  // x86-64 and aarch64: little endian
    data[13 * i + 12] = i < scan.classes.size() ? static_cast<std::uint8_t>(scan.classes[i]) : 0;
  }
}

void to_msg(const ObstacleArray& obstacles, std::int64_t stamp_ns, kestrel_msgs::msg::ObstacleArray* msg) {
  msg->header().stamp(runtime::to_time_msg(stamp_ns));
  msg->header().frame_id(kWorldFrame);
  msg->frame_index(obstacles.frame_index);
  std::vector<kestrel_msgs::msg::Obstacle>& out = msg->obstacles();
  out.resize(obstacles.obstacles.size());
  for (std::size_t i = 0; i < obstacles.obstacles.size(); ++i) {
    const Obstacle& o = obstacles.obstacles[i];
    kestrel_msgs::msg::Obstacle& m = out[i];
    m.id(o.id);
    m.classification(static_cast<std::uint8_t>(o.classification));
    m.class_final(o.class_final);
    m.lost(o.lost);
    m.position(runtime::to_point(o.position));
    m.velocity(runtime::to_vector3(o.velocity));
    m.semi_axes(runtime::to_vector3(o.semi_axes));
    m.inflation_m(static_cast<float>(o.inflation_m));
    m.orientation(runtime::to_quaternion(o.orientation));
    m.position_covariance(row_major(o.position_covariance));
    m.velocity_covariance(row_major(o.velocity_covariance));
    m.age_s(o.age_s);
    m.point_count(o.point_count);
    m.history().resize(o.history.size());
    for (std::size_t h = 0; h < o.history.size(); ++h) {
      kestrel_msgs::msg::ObstacleFootprint& f = m.history()[h];
      f.stamp(runtime::to_time_msg(o.history[h].stamp_s));
      f.center(runtime::to_point(o.history[h].center_m));
      f.half_extent(runtime::to_vector3(o.history[h].half_extent_m));
    }
  }
}

}  // namespace kestrel::perception::msgs
