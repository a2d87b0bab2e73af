#include "frame_cache.hpp"

#include <cstdint>
#include <fstream>

namespace kestrel::bench {
namespace {

template <class T>
void put(std::ofstream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
bool get(std::ifstream& i, T* v) {
  return static_cast<bool>(i.read(reinterpret_cast<char*>(v), sizeof(T)));
}
void put_vec(std::ofstream& o, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) put(o, v[k]);
}
bool get_vec(std::ifstream& i, Eigen::Vector3d* v) {
  for (int k = 0; k < 3; ++k) {
    if (!get(i, &(*v)[k])) return false;
  }
  return true;
}

}  // namespace

bool save_frames(const std::string& path, const std::string& tag, const std::vector<Frame>& frames) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  const std::uint64_t tag_size = tag.size(), count = frames.size();
  put(o, tag_size);
  o.write(tag.data(), static_cast<std::streamsize>(tag.size()));
  put(o, count);
  for (const Frame& f : frames) {
    put_vec(o, f.vehicle_m);
    put(o, static_cast<std::uint64_t>(f.raw_points));
    put(o, f.scan.frame_index);
    put(o, f.scan.stamp_s);
    put_vec(o, f.scan.sensor_origin_m);
    put(o, f.scan.max_range_m);
    put(o, static_cast<std::uint64_t>(f.scan.points_m.size()));
    o.write(reinterpret_cast<const char*>(f.scan.points_m.data()),
            static_cast<std::streamsize>(f.scan.points_m.size() * sizeof(Eigen::Vector3f)));
    o.write(reinterpret_cast<const char*>(f.scan.classes.data()), static_cast<std::streamsize>(f.scan.classes.size()));
    put(o, f.obstacles.frame_index);
    put(o, f.obstacles.stamp_s);
    put(o, static_cast<std::uint64_t>(f.obstacles.obstacles.size()));
    for (const auto& ob : f.obstacles.obstacles) {
      put(o, ob.id);
      put(o, ob.classification);
      put(o, ob.class_final);
      put(o, ob.lost);
      put_vec(o, ob.ellipsoid.position);
      put_vec(o, ob.ellipsoid.velocity);
      put_vec(o, ob.ellipsoid.semi_axes);
      for (int k = 0; k < 9; ++k) put(o, ob.ellipsoid.rotation.data()[k]);
      put(o, ob.ellipsoid.stamp);
      put(o, static_cast<std::uint64_t>(ob.history.size()));
      for (const auto& h : ob.history) {
        put(o, h.stamp_s);
        put_vec(o, h.center_m);
        put_vec(o, h.half_extent_m);
      }
    }
  }
  return static_cast<bool>(o);
}

bool load_frames(const std::string& path, const std::string& tag, std::vector<Frame>* frames) {
  std::ifstream i(path, std::ios::binary);
  std::uint64_t tag_size = 0, count = 0;
  if (!get(i, &tag_size) || tag_size != tag.size()) return false;
  std::string stored(tag_size, '\0');
  if (!i.read(stored.data(), static_cast<std::streamsize>(tag_size)) || stored != tag) return false;
  if (!get(i, &count)) return false;
  frames->assign(count, Frame{});
  for (Frame& f : *frames) {
    std::uint64_t raw = 0, n = 0, m = 0;
    if (!get_vec(i, &f.vehicle_m) || !get(i, &raw)) return false;
    f.raw_points = raw;
    if (!get(i, &f.scan.frame_index) || !get(i, &f.scan.stamp_s) || !get_vec(i, &f.scan.sensor_origin_m) ||
        !get(i, &f.scan.max_range_m) || !get(i, &n) || n > (1u << 26)) {
      return false;
    }
    f.scan.points_m.resize(n);
    f.scan.classes.resize(n);
    i.read(reinterpret_cast<char*>(f.scan.points_m.data()), static_cast<std::streamsize>(n * sizeof(Eigen::Vector3f)));
    i.read(reinterpret_cast<char*>(f.scan.classes.data()), static_cast<std::streamsize>(n));
    if (!get(i, &f.obstacles.frame_index) || !get(i, &f.obstacles.stamp_s) || !get(i, &m) || m > 10000) return false;
    f.obstacles.obstacles.resize(m);
    for (auto& ob : f.obstacles.obstacles) {
      std::uint64_t h = 0;
      if (!get(i, &ob.id) || !get(i, &ob.classification) || !get(i, &ob.class_final) || !get(i, &ob.lost) ||
          !get_vec(i, &ob.ellipsoid.position) || !get_vec(i, &ob.ellipsoid.velocity) ||
          !get_vec(i, &ob.ellipsoid.semi_axes)) {
        return false;
      }
      for (int k = 0; k < 9; ++k) {
        if (!get(i, &ob.ellipsoid.rotation.data()[k])) return false;
      }
      if (!get(i, &ob.ellipsoid.stamp) || !get(i, &h) || h > 10000) return false;
      ob.history.resize(h);
      for (auto& b : ob.history) {
        if (!get(i, &b.stamp_s) || !get_vec(i, &b.center_m) || !get_vec(i, &b.half_extent_m)) return false;
      }
    }
  }
  return static_cast<bool>(i);
}

}  // namespace kestrel::bench
