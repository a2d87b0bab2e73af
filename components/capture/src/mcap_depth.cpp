#include "kestrel/capture/mcap_depth.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "kestrel/recording/mcap_reader.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::capture {

using recording::McapMessageView;

namespace {

// The generated type's own deserialiser over the message's CDR bytes (encapsulation included).
template <class T>
bool decode(const McapMessageView& m, T* out) {
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<uint8_t*>(m.data)), m.size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    out->deserialize(cdr);
    return true;
  } catch (...) {
    return false;  // a length that runs past the end, an invalid value
  }
}

int64_t stamp_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<int64_t>(t.sec()) * 1000000000LL + static_cast<int64_t>(t.nanosec());
}

CameraModel camera_of(const sensor_msgs::msg::CameraInfo& info) {
  CameraModel c;
  c.pinhole.width = static_cast<int>(info.width());
  c.pinhole.height = static_cast<int>(info.height());
  c.pinhole.fx = info.k()[0];
  c.pinhole.fy = info.k()[4];
  c.pinhole.cx = info.k()[2];
  c.pinhole.cy = info.k()[5];
  c.distortion_model = info.distortion_model();
  for (std::size_t i = 0; i < c.distortion.size() && i < info.d().size(); ++i) c.distortion[i] = info.d()[i];
  return c;
}

PoseSample pose_of(const nav_msgs::msg::Odometry& o) {
  PoseSample p;
  p.stamp_ns = stamp_ns(o.header().stamp());
  const auto& q = o.pose().pose().orientation();
  const auto& x = o.pose().pose().position();
  p.position_m = Eigen::Vector3d(x.x(), x.y(), x.z());
  p.q_world_body = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  const auto& v = o.twist().twist().linear();
  const auto& w = o.twist().twist().angular();
  p.velocity_body_mps = Eigen::Vector3d(v.x(), v.y(), v.z());
  p.angular_velocity_body_radps = Eigen::Vector3d(w.x(), w.y(), w.z());
  return p;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

struct McapDepthSource::Impl {
  explicit Impl(const std::string& path) : reader(path) {}
  recording::McapReader reader;
  std::size_t cached = static_cast<std::size_t>(-1);  // the chunk in records
  std::vector<uint8_t> records;
};

bool is_mcap_file(const std::string& path) {
  char magic[8] = {};
  std::ifstream f(path, std::ios::binary);
  return f.read(magic, sizeof(magic)) && std::memcmp(magic, recording::kMcapMagic, sizeof(magic)) == 0;
}

McapDepthSource::McapDepthSource(const std::string& path, bool want_poses, std::vector<IndexProblem>* problems) {
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const recording::McapError& e) {
    throw std::runtime_error(e.what());
  }
  const recording::McapReader& r = impl_->reader;
  if (!r.indexed()) {
    throw std::runtime_error(path + ": " + r.summary_problem() + " (`kestrel bag recover " + path +
                             "` writes an indexed copy)");
  }
  uint16_t image = 0, info = 0, odometry = 0;
  for (const auto& [id, c] : r.channels()) {
    if (c.message_encoding != "cdr") continue;
    if (image == 0 && ends_with(c.topic, "/camera/depth/image_rect_raw")) {
      image = id;
      topic_ = c.topic;
    }
    if (info == 0 && ends_with(c.topic, "/camera/depth/camera_info")) info = id;
    if (odometry == 0 && ends_with(c.topic, "/vehicle/odometry")) odometry = id;
  }
  if (image == 0) {
    throw std::runtime_error(path + ": no camera/depth/image_rect_raw channel (a recording made without depth?)");
  }
  if (info == 0) throw std::runtime_error(path + ": no camera/depth/camera_info channel: the frames have no intrinsics");
  if (want_poses && odometry == 0) {
    throw std::runtime_error(path + ": no vehicle/odometry channel (replay.odometry.publish is true)");
  }
  std::vector<std::pair<int64_t, CameraModel>> cameras;
  recording::McapReadOptions only;
  only.channels = {image, info};
  if (want_poses) only.channels.insert(odometry);
  const auto& chunks = r.chunk_indexes();
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    try {
      r.read_chunk_messages(chunks[i], only, [&](const McapMessageView& m) {
        const std::string where = path + ": offset " + std::to_string(m.chunk_offset) + " +" + std::to_string(m.offset_in_chunk);
        if (m.channel_id == info) {
          sensor_msgs::msg::CameraInfo ci;
          if (!decode(m, &ci) || ci.k().size() < 6) {
            problems->push_back({"index_lines_unparsable", where + ": a camera_info that does not decode"});
          } else {
            cameras.emplace_back(stamp_ns(ci.header().stamp()), camera_of(ci));
          }
        } else if (m.channel_id == image) {
          sensor_msgs::msg::Image img;
          if (!decode(m, &img)) {
            problems->push_back({"index_lines_unparsable", where + ": a depth image that does not decode"});
          } else {
            frames_.push_back({stamp_ns(img.header().stamp()), {}, where, i, m.offset_in_chunk});
          }
        } else {
          nav_msgs::msg::Odometry o;
          if (!decode(m, &o)) {
            problems->push_back({"index_lines_unparsable", where + ": an odometry message that does not decode"});
          } else {
            poses_.push_back(pose_of(o));
          }
        }
        return true;
      });
    } catch (const recording::McapError& e) {
      problems->push_back({"index_lines_unparsable", std::string(e.what()) + " (the chunk's frames are skipped)"});
    }
  }
  if (frames_.empty() && problems->empty()) {
    throw std::runtime_error(path + ": " + topic_ + " holds no message (a recording made without depth?)");
  }
  if (cameras.empty()) throw std::runtime_error(path + ": no camera_info decodes: the frames have no intrinsics");
  // Each frame takes the intrinsics published with it, or the latest before it.
  std::stable_sort(cameras.begin(), cameras.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::stable_sort(frames_.begin(), frames_.end(), [](const Frame& a, const Frame& b) { return a.stamp_ns < b.stamp_ns; });
  std::stable_sort(poses_.begin(), poses_.end(), [](const PoseSample& a, const PoseSample& b) { return a.stamp_ns < b.stamp_ns; });
  for (auto& f : frames_) {
    auto it = std::upper_bound(cameras.begin(), cameras.end(), f.stamp_ns,
                               [](int64_t t, const auto& c) { return t < c.first; });
    f.camera = it == cameras.begin() ? cameras.front().second : std::prev(it)->second;
  }
}

McapDepthSource::~McapDepthSource() = default;

std::string McapDepthSource::load(std::size_t i, std::vector<uint16_t>* depth_mm) {
  const Frame& f = frames_.at(i);
  try {
    const auto& chunk = impl_->reader.chunk_indexes().at(f.chunk);
    if (impl_->cached != f.chunk) {
      impl_->cached = static_cast<std::size_t>(-1);
      impl_->reader.read_chunk(chunk, &impl_->records);
      impl_->cached = f.chunk;
    }
    sensor_msgs::msg::Image img;
    if (!decode(impl_->reader.message_at(chunk, impl_->records, f.offset_in_chunk), &img)) {
      return f.where + ": the depth image does not decode";
    }
    const PinholeCamera& c = f.camera.pinhole;
    if (img.encoding() != "16UC1" || img.is_bigendian() != 0) {
      return f.where + ": encoding '" + img.encoding() + "', expected little-endian 16UC1 (millimetres)";
    }
    if (static_cast<int>(img.width()) != c.width || static_cast<int>(img.height()) != c.height ||
        img.step() < img.width() * 2 || img.data().size() < static_cast<std::size_t>(img.step()) * img.height()) {
      return f.where + ": a " + std::to_string(img.width()) + "x" + std::to_string(img.height()) +
             " image (step " + std::to_string(img.step()) + ", " + std::to_string(img.data().size()) +
             " bytes), the camera is " + std::to_string(c.width) + "x" + std::to_string(c.height);
    }
    depth_mm->resize(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height));
    for (int row = 0; row < c.height; ++row) {
      std::memcpy(depth_mm->data() + static_cast<std::size_t>(row) * c.width,
                  img.data().data() + static_cast<std::size_t>(row) * img.step(), static_cast<std::size_t>(c.width) * 2);
    }
    return "";
  } catch (const recording::McapError& e) {
    return e.what();
  }
}

}  // namespace kestrel::capture
