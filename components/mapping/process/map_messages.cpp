#include "map_messages.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "kestrel/runtime/convert.hpp"
#include "sensor_msgs/msg/PointField.h"

namespace kestrel::mapping::msgs {
namespace {

using sensor_msgs::msg::PointField;
namespace PF = sensor_msgs::msg::PointField_Constants;

// Most points accepted from the wire, the library's own limit (scan_rays.hpp): ten full frames.
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 22;

const PointField* find_field(const std::vector<PointField>& fields, const char* name) {
  for (const PointField& f : fields) {
    if (f.name() == name) return &f;
  }
  return nullptr;
}

PointClass to_class(std::uint8_t v) {
  switch (v) {
    case kestrel_msgs::msg::Scan_Constants::CLASS_STATIC:
      return PointClass::kStatic;
    case kestrel_msgs::msg::Scan_Constants::CLASS_DYNAMIC:
      return PointClass::kDynamic;
    default:
      return PointClass::kUnknown;
  }
}

Eigen::Vector3d vec(const geometry_msgs::msg::Vector3& v) { return runtime::from_msg(v); }

}  // namespace

std::string from_msg(const kestrel_msgs::msg::Scan& msg, Scan* out) {
  const sensor_msgs::msg::PointCloud2& c = msg.cloud();
  std::ostringstream why;
  why << "scan " << msg.frame_index() << ": ";
  if (c.is_bigendian()) return why.str() + "big-endian cloud not supported";
  const std::uint64_t n = static_cast<std::uint64_t>(c.width()) * c.height();
  if (n > kMaxPoints) {
    why << n << " points, more than the " << kMaxPoints << " a scan may hold";
    return why.str();
  }
  const PointField* fx = find_field(c.fields(), "x");
  const PointField* fy = find_field(c.fields(), "y");
  const PointField* fz = find_field(c.fields(), "z");
  const PointField* fc = find_field(c.fields(), "class");
  for (const PointField* f : {fx, fy, fz}) {
    if (f == nullptr) return why.str() + "cloud lacks a field x, y or z";
    if (f->datatype() != PF::FLOAT32 || f->count() != 1 ||
        static_cast<std::uint64_t>(f->offset()) + 4 > c.point_step()) {
      why << "field " << f->name() << " must be one FLOAT32 inside point_step " << c.point_step();
      return why.str();
    }
  }
  if (fc != nullptr && (fc->datatype() != PF::UINT8 || fc->count() != 1 ||
                        static_cast<std::uint64_t>(fc->offset()) + 1 > c.point_step())) {
    return why.str() + "field class must be one UINT8 inside point_step";
  }
  if (n > 0 && static_cast<std::uint64_t>(c.row_step()) < static_cast<std::uint64_t>(c.width()) * c.point_step()) {
    why << "row_step " << c.row_step() << " < width " << c.width() << " x point_step " << c.point_step();
    return why.str();
  }
  if (n > 0 && static_cast<std::uint64_t>(c.data().size()) < static_cast<std::uint64_t>(c.row_step()) * c.height()) {
    why << "cloud data is " << c.data().size() << " bytes, row_step x height needs "
        << static_cast<std::uint64_t>(c.row_step()) * c.height();
    return why.str();
  }
  out->frame_index = msg.frame_index();
  out->stamp_s = runtime::to_seconds(msg.header().stamp());
  out->sensor_origin_m = runtime::from_msg(msg.sensor_origin());
  out->max_range_m = msg.max_range_m();
  out->points_m.resize(static_cast<std::size_t>(n));
  out->classes.clear();
  if (fc != nullptr) out->classes.resize(static_cast<std::size_t>(n));
  const std::uint8_t* data = c.data().data();
  std::size_t i = 0;
  for (std::uint32_t r = 0; r < c.height(); ++r) {
    for (std::uint32_t col = 0; col < c.width(); ++col, ++i) {
      const std::uint8_t* p = data + static_cast<std::size_t>(r) * c.row_step() + static_cast<std::size_t>(col) * c.point_step();
      float xyz[3];
      std::memcpy(&xyz[0], p + fx->offset(), 4);  // little endian on every supported host
      std::memcpy(&xyz[1], p + fy->offset(), 4);
      std::memcpy(&xyz[2], p + fz->offset(), 4);
      out->points_m[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
      if (fc != nullptr) out->classes[i] = to_class(p[fc->offset()]);
    }
  }
  return "";
}

void to_msg(const Scan& scan, kestrel_msgs::msg::Scan* msg) {
  msg->header().stamp(runtime::to_time_msg(scan.stamp_s));
  msg->header().frame_id(kWorldFrame);
  msg->frame_index(scan.frame_index);
  msg->sensor_origin(runtime::to_point(scan.sensor_origin_m));
  msg->max_range_m(static_cast<float>(scan.max_range_m));
  sensor_msgs::msg::PointCloud2& c = msg->cloud();
  c.header(msg->header());
  c.height(1);
  c.width(static_cast<std::uint32_t>(scan.points_m.size()));
  c.fields().clear();
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    PointField f;
    f.name(names[k]);
    f.offset(static_cast<std::uint32_t>(4 * k));
    f.datatype(PF::FLOAT32);
    f.count(1);
    c.fields().push_back(f);
  }
  PointField fc;
  fc.name("class");
  fc.offset(12);
  fc.datatype(PF::UINT8);
  fc.count(1);
  c.fields().push_back(fc);
  c.is_bigendian(false);
  c.point_step(13);
  c.row_step(13 * c.width());
  c.is_dense(false);
  std::vector<std::uint8_t>& data = c.data();
  data.resize(static_cast<std::size_t>(13) * scan.points_m.size());
  for (std::size_t i = 0; i < scan.points_m.size(); ++i) {
    std::memcpy(&data[13 * i], scan.points_m[i].data(), 12);
    data[13 * i + 12] = scan.classes.empty() ? 0 : static_cast<std::uint8_t>(scan.classes[i]);
  }
}

std::string from_msg(const kestrel_msgs::msg::ObstacleArray& msg, ObstacleList* out) {
  out->frame_index = msg.frame_index();
  out->stamp_s = runtime::to_seconds(msg.header().stamp());
  out->obstacles.clear();
  out->obstacles.reserve(msg.obstacles().size());
  for (const kestrel_msgs::msg::Obstacle& o : msg.obstacles()) {
    TrackedObstacle t;
    t.id = o.id();
    if (o.classification() > kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC) {
      std::ostringstream os;
      os << "obstacles " << msg.frame_index() << ": obstacle " << o.id() << " has classification "
         << static_cast<int>(o.classification()) << ", not 0, 1 or 2";
      return os.str();
    }
    t.classification = static_cast<PointClass>(o.classification());
    t.class_final = o.class_final();
    t.lost = o.lost();
    t.ellipsoid.position = runtime::from_msg(o.position());
    t.ellipsoid.velocity = vec(o.velocity());
    t.ellipsoid.semi_axes = vec(o.semi_axes()) + Eigen::Vector3d::Constant(o.inflation_m());
    t.ellipsoid.stamp = out->stamp_s;
    const Eigen::Vector4d q = runtime::from_msg(o.orientation()).coeffs();
    if (q.allFinite() && q.norm() > 1e-9) {
      t.ellipsoid.rotation = Eigen::Quaterniond(Eigen::Vector4d(q / q.norm())).toRotationMatrix();
    } else {
      t.ellipsoid.rotation = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    t.history.reserve(o.history().size());
    for (const kestrel_msgs::msg::ObstacleFootprint& f : o.history()) {
      t.history.push_back(FootprintBox{runtime::to_seconds(f.stamp()), runtime::from_msg(f.center()), vec(f.half_extent())});
    }
    out->obstacles.push_back(std::move(t));
  }
  return "";
}

void to_msg(const ObstacleList& list, kestrel_msgs::msg::ObstacleArray* msg) {
  msg->header().stamp(runtime::to_time_msg(list.stamp_s));
  msg->header().frame_id(kWorldFrame);
  msg->frame_index(list.frame_index);
  msg->obstacles().clear();
  for (const TrackedObstacle& t : list.obstacles) {
    kestrel_msgs::msg::Obstacle o;
    o.id(t.id);
    o.classification(static_cast<std::uint8_t>(t.classification));
    o.class_final(t.class_final);
    o.lost(t.lost);
    o.position(runtime::to_point(t.ellipsoid.center_at(list.stamp_s)));
    o.velocity(runtime::to_vector3(t.ellipsoid.velocity));
    o.semi_axes(runtime::to_vector3(t.ellipsoid.semi_axes));
    o.inflation_m(0.0f);
    o.orientation(runtime::to_quaternion(Eigen::Quaterniond(t.ellipsoid.rotation)));
    for (const FootprintBox& f : t.history) {
      kestrel_msgs::msg::ObstacleFootprint fp;
      fp.stamp(runtime::to_time_msg(f.stamp_s));
      fp.center(runtime::to_point(f.center_m));
      fp.half_extent(runtime::to_vector3(f.half_extent_m));
      o.history().push_back(fp);
    }
    msg->obstacles().push_back(std::move(o));
  }
}

void to_msg(const LocalGrid& grid, double stamp_s, kestrel_msgs::msg::LocalMap* msg) {
  msg->header().stamp(runtime::to_time_msg(stamp_s));
  msg->header().frame_id(kWorldFrame);
  msg->origin(runtime::to_point(grid.origin()));
  msg->resolution_m(static_cast<float>(grid.resolution()));
  msg->size_x(static_cast<std::uint32_t>(grid.size().x()));
  msg->size_y(static_cast<std::uint32_t>(grid.size().y()));
  msg->size_z(static_cast<std::uint32_t>(grid.size().z()));
  msg->inflation_m(static_cast<float>(grid.inflation()));
  msg->occupied(grid.occupied_bits());
  msg->inflated(grid.inflated_bits());
  msg->unknown(grid.unknown_bits());
}

LocalGrid from_msg(const kestrel_msgs::msg::LocalMap& msg) {
  const auto dim = [](std::uint32_t v) {
    if (v > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) throw std::invalid_argument("LocalMap: size too large");
    return static_cast<int>(v);
  };
  return LocalGrid::from_bits(runtime::from_msg(msg.origin()), msg.resolution_m(),
                              Eigen::Vector3i(dim(msg.size_x()), dim(msg.size_y()), dim(msg.size_z())), msg.inflation_m(),
                              msg.occupied(), msg.inflated(), msg.unknown());
}

void to_msg(const OctomapSnapshot& snapshot, double stamp_s, kestrel_msgs::msg::Octomap* msg) {
  msg->header().stamp(runtime::to_time_msg(stamp_s));
  msg->header().frame_id(kWorldFrame);
  msg->binary(true);
  msg->id(snapshot.id);
  msg->resolution(snapshot.resolution_m);
  msg->data(snapshot.data);
}

}  // namespace kestrel::mapping::msgs
