#include "kestrel/mapping/global_map.hpp"

#include <octomap/OcTree.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bt_format.hpp"
#include "key_set.hpp"
#include "ray_walk.hpp"
#include "refree_cells.hpp"
#include "scan_rays.hpp"

namespace kestrel::mapping {
namespace {

constexpr int kKeyOffset = 32768;  // octomap::OcTree::tree_max_val at depth 16

bool key_in_range(const Eigen::Vector3i& k) {
  return (k.array() >= GlobalMap::kMinKey).all() && (k.array() <= GlobalMap::kMaxKey).all();
}
octomap::OcTreeKey to_octree_key(const Eigen::Vector3i& k) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(k.x() + kKeyOffset),
                            static_cast<octomap::key_type>(k.y() + kKeyOffset),
                            static_cast<octomap::key_type>(k.z() + kKeyOffset));
}
std::uint64_t pack(const Eigen::Vector3i& k) {
  return static_cast<std::uint64_t>(k.x() + kKeyOffset) | (static_cast<std::uint64_t>(k.y() + kKeyOffset) << 16) |
         (static_cast<std::uint64_t>(k.z() + kKeyOffset) << 32);
}

std::unique_ptr<octomap::OcTree> make_tree(const GlobalMapConfig& c) {
  auto tree = std::make_unique<octomap::OcTree>(c.resolution_m);
  tree->setProbHit(c.occupancy.prob_hit);
  tree->setProbMiss(c.occupancy.prob_miss);
  tree->setClampingThresMin(c.occupancy.clamp_min);
  tree->setClampingThresMax(c.occupancy.clamp_max);
  tree->setOccupancyThres(c.occupancy.occupied_threshold);
  return tree;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void GlobalMapConfig::validate() const {
  if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
    throw std::invalid_argument("global map: resolution_m must be positive and finite");
  }
  occupancy.validate();
}

namespace {

// The box of keys one scan can reach, a bit per cell for "an end point is in it" and "a ray
// crosses it" (with a 5 m range about 130 KB each, so the many revisits near the sensor stay in
// cache). Phase 1 marks, phase 2 updates every marked cell once, in key order.
class ScanWindow {
 public:
  // False if the box holds more than max_bits cells (then the caller uses a hash set).
  bool reset(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, std::size_t max_bits) {
    size_ = hi - lo + Eigen::Vector3i::Ones();
    const double n = static_cast<double>(size_.x()) * size_.y() * size_.z();
    if (n > static_cast<double>(max_bits)) return false;
    lo_ = lo;
    sxy_ = static_cast<std::size_t>(size_.x()) * static_cast<std::size_t>(size_.y());
    hits_.assign((static_cast<std::size_t>(n) + 63) / 64, 0);
    rays_.assign(hits_.size(), 0);
    return true;
  }
  std::size_t index(const Eigen::Vector3i& key) const {
    const Eigen::Vector3i d = key - lo_;
    return static_cast<std::size_t>(d.x()) + static_cast<std::size_t>(size_.x()) * static_cast<std::size_t>(d.y()) +
           sxy_ * static_cast<std::size_t>(d.z());
  }
  void mark_hit(const Eigen::Vector3i& key) { set(&hits_, index(key)); }
  // visit(key, is_hit) for every marked cell.
  template <class Visit>
  void for_each_marked(Visit&& visit) const {
    for (std::size_t w = 0; w < hits_.size(); ++w) {
      const std::uint64_t hits = hits_[w];
      std::uint64_t any = hits | rays_[w];
      while (any != 0) {
        const int b = __builtin_ctzll(any);
        any &= any - 1;
        const std::size_t i = (w << 6) + static_cast<std::size_t>(b);
        const std::size_t z = i / sxy_, rest = i % sxy_;
        const Eigen::Vector3i key = lo_ + Eigen::Vector3i(static_cast<int>(rest % static_cast<std::size_t>(size_.x())),
                                                          static_cast<int>(rest / static_cast<std::size_t>(size_.x())),
                                                          static_cast<int>(z));
        visit(key, static_cast<bool>((hits >> b) & 1u));
      }
    }
  }

  // walk_ray's walker: marks the cells a ray crosses; the window holds all of them.
  // 32-bit index and strides (the window holds at most 64 M cells): a store to the bit words
  // (unsigned long) cannot alias them, so they stay in registers.
  struct Marker {
    std::uint64_t* bits;
    std::uint32_t idx = 0;
    std::int32_t stride[3];
    const ScanWindow* window;
    bool begin(const Eigen::Vector3i& key) {
      idx = static_cast<std::uint32_t>(window->index(key));
      bits[idx >> 6] |= std::uint64_t{1} << (idx & 63);
      return true;
    }
    bool advance(int axis, int step) {
      idx = static_cast<std::uint32_t>(static_cast<std::int32_t>(idx) + step * stride[axis]);
      bits[idx >> 6] |= std::uint64_t{1} << (idx & 63);
      return true;
    }
  };
  Marker marker() {
    return Marker{rays_.data(), 0, {1, size_.x(), static_cast<std::int32_t>(sxy_)}, this};
  }

 private:
  static void set(std::vector<std::uint64_t>* bits, std::size_t i) { (*bits)[i >> 6] |= std::uint64_t{1} << (i & 63); }
  Eigen::Vector3i lo_, size_;
  std::size_t sxy_ = 0;
  std::vector<std::uint64_t> hits_, rays_;
};

struct HashSeen {
  KeySet* set;
  bool insert(const Eigen::Vector3i& key) { return set->insert(pack(key)); }
};

constexpr std::size_t kMaxWindowBits = std::size_t{64} << 20;  // 8 MiB of bits

}  // namespace

struct GlobalMap::Impl {
  GlobalMapConfig config;
  LogOddsModel model;
  double inv_res;
  std::unique_ptr<octomap::OcTree> tree;
  ScanWindow window;
  KeySet hashed;
  std::vector<Ray> rays;

  explicit Impl(const GlobalMapConfig& c)
      : config((c.validate(), c)), model(c.occupancy), inv_res(1.0 / c.resolution_m), tree(make_tree(c)) {}

  // One cell's update, as OcTree::updateNode(key, delta, lazy_eval = true) does it: OctoMap's
  // updateNodeLogOdds is the same add-then-clamp in float as LogOddsModel::updated. An existing
  // full-depth leaf is found with one descent and changed in place; a missing or pruned node
  // goes through updateNode, which creates or expands it. Lazy: inner nodes are not needed by
  // the leaf queries or the binary writer, and prune() before writing restores compactness.
  void update(const Eigen::Vector3i& key, float delta) {
    const octomap::OcTreeKey k = to_octree_key(key);
    octomap::OcTreeNode* node = tree->getRoot();
    if (node != nullptr) {
      const int depth = static_cast<int>(tree->getTreeDepth());
      for (int i = depth - 1; i >= 0; --i) {
        const unsigned pos = octomap::computeChildIdx(k, i);
        if (!tree->nodeChildExists(node, pos)) {
          node = nullptr;
          break;
        }
        node = tree->getNodeChild(node, pos);
      }
    }
    if (node != nullptr) {
      node->setLogOdds(model.updated(node->getLogOdds(), delta));
    } else {
      tree->updateNode(k, delta, /*lazy_eval=*/true);
    }
  }

  // walk_ray's walker: marks each cell free once per scan, stops at the edge of the key range.
  template <class Seen>
  struct Walker {
    Impl* map;
    Seen* seen;
    Eigen::Vector3i key;
    std::size_t missed = 0;
    void visit() {
      if (seen->insert(key)) {
        map->update(key, map->model.miss());
        ++missed;
      }
    }
    bool begin(const Eigen::Vector3i& k) {
      if (!key_in_range(k)) return false;
      key = k;
      visit();
      return true;
    }
    bool advance(int axis, int step) {
      key[axis] += step;
      if (key[axis] < kMinKey || key[axis] > kMaxKey) return false;
      visit();
      return true;
    }
  };

  // Rays within the key range: the walk stops at its edge, like the range check below.
  void integrate_window(const Eigen::Vector3d& o, ScanResult* result) {
    for (const Ray& ray : rays) {
      if (!ray.hit) continue;
      if (!key_in_range(ray.end_key)) {
        ++result->hits_outside;
        continue;
      }
      window.mark_hit(ray.end_key);
    }
    const Eigen::Vector3i key_origin = mapping::key_of(o, inv_res);
    RangeClipped clipped{window.marker(), key_origin};
    for (const Ray& ray : rays) walk_ray(o, ray.end, key_origin, ray.end_key, inv_res, clipped);
    const float hit = model.hit(), miss = model.miss();
    window.for_each_marked([&](const Eigen::Vector3i& key, bool is_hit) {
      update(key, is_hit ? hit : miss);
      ++(is_hit ? result->cells_hit : result->cells_missed);
    });
  }
  // Stops a walk at the edge of the octree's key range (the window is clipped to it).
  struct RangeClipped {
    ScanWindow::Marker marker;
    Eigen::Vector3i key;
    bool begin(const Eigen::Vector3i& k) {
      if (!key_in_range(k)) return false;
      key = k;
      return marker.begin(k);
    }
    bool advance(int axis, int step) {
      key[axis] += step;
      if (key[axis] < kMinKey || key[axis] > kMaxKey) return false;
      return marker.advance(axis, step);
    }
  };

  template <class Seen>
  void integrate_rays(const Eigen::Vector3d& o, Seen& seen, ScanResult* result) {
    for (const Ray& ray : rays) {
      if (!ray.hit) continue;
      if (!key_in_range(ray.end_key)) {
        ++result->hits_outside;
        continue;
      }
      if (seen.insert(ray.end_key)) {
        update(ray.end_key, model.hit());
        ++result->cells_hit;
      }
    }
    Walker<Seen> walker{this, &seen, Eigen::Vector3i::Zero()};
    const Eigen::Vector3i key_origin = mapping::key_of(o, inv_res);
    for (const Ray& ray : rays) walk_ray(o, ray.end, key_origin, ray.end_key, inv_res, walker);
    result->cells_missed = walker.missed;
  }
};

GlobalMap::GlobalMap(const GlobalMapConfig& config) : impl_(std::make_unique<Impl>(config)) {}
GlobalMap::~GlobalMap() = default;
GlobalMap::GlobalMap(GlobalMap&&) noexcept = default;
GlobalMap& GlobalMap::operator=(GlobalMap&&) noexcept = default;

const GlobalMapConfig& GlobalMap::config() const { return impl_->config; }
const LogOddsModel& GlobalMap::model() const { return impl_->model; }

Eigen::Vector3i GlobalMap::key_of(const Eigen::Vector3d& p) const { return mapping::key_of(p, impl_->inv_res); }

ScanResult GlobalMap::integrate(const Scan& scan) {
  ScanResult result;
  result.refusal = scan_refusal(scan);
  if (!result.refusal.empty()) return result;
  const Eigen::Vector3d& o = scan.sensor_origin_m;
  if ((o.array().abs() * impl_->inv_res > kMaxKeyMagnitude / 2).any() || !key_in_range(key_of(o))) {
    std::ostringstream os;
    const double half = kKeyOffset * impl_->config.resolution_m;
    os << "scan " << scan.frame_index << ": sensor origin (" << o.x() << ", " << o.y() << ", " << o.z()
       << ") is outside the octree's bounds (+-" << half << " m)";
    result.refusal = os.str();
    return result;
  }
  result.accepted = true;
  prepare_rays(scan, impl_->inv_res, &impl_->rays, &result);
  // Every cell a ray visits lies in the key box of its origin and end, clipped to the key range.
  Eigen::Vector3i lo = key_of(o), hi = lo;
  for (const Ray& ray : impl_->rays) {
    lo = lo.cwiseMin(ray.end_key);
    hi = hi.cwiseMax(ray.end_key);
  }
  lo = lo.cwiseMax(Eigen::Vector3i::Constant(kMinKey));
  hi = hi.cwiseMin(Eigen::Vector3i::Constant(kMaxKey));
  if (impl_->window.reset(lo, hi, kMaxWindowBits)) {
    impl_->integrate_window(o, &result);
  } else {
    impl_->hashed.clear();
    HashSeen seen{&impl_->hashed};
    impl_->integrate_rays(o, seen, &result);
  }
  return result;
}

RefreeResult GlobalMap::refree(const ObstacleList& list, const RefreeConfig& config) {
  RefreeResult result;
  result.obstacles = list.obstacles.size();
  const KeyBox clip{Eigen::Vector3i::Constant(kMinKey), Eigen::Vector3i::Constant(kMaxKey)};
  const float free_value = impl_->model.min();
  octomap::OcTree& tree = *impl_->tree;
  for (const TrackedObstacle& ob : list.obstacles) {
    if (!refree_applies(ob, config)) continue;
    ++result.dynamic_applied;
    for_each_refree_key(
        ob, list.stamp_s, impl_->config.resolution_m, config, clip,
        [&](const Eigen::Vector3i& key) {
          const octomap::OcTreeKey k = to_octree_key(key);
          const octomap::OcTreeNode* node = tree.search(k);
          if (node == nullptr || node->getLogOdds() <= free_value) return;
          if (impl_->model.occupied(node->getLogOdds())) ++result.occupied_freed;
          tree.setNodeValue(k, free_value, /*lazy_eval=*/true);
          ++result.cells_freed;
        },
        &result);
  }
  return result;
}

std::optional<float> GlobalMap::log_odds(const Eigen::Vector3i& key) const {
  if (!key_in_range(key)) return std::nullopt;
  const octomap::OcTreeNode* node = impl_->tree->search(to_octree_key(key));
  if (node == nullptr) return std::nullopt;
  return node->getLogOdds();
}

bool GlobalMap::occupied(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || (p.array().abs() * impl_->inv_res > kMaxKeyMagnitude).any()) return false;
  const auto v = log_odds(key_of(p));
  return v && impl_->model.occupied(*v);
}

bool GlobalMap::known(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || (p.array().abs() * impl_->inv_res > kMaxKeyMagnitude).any()) return false;
  return log_odds(key_of(p)).has_value();
}

void GlobalMap::for_each_leaf(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                              const std::function<void(const Eigen::Vector3i&, int, float)>& visit) const {
  const Eigen::Vector3i clo = lo.cwiseMax(Eigen::Vector3i::Constant(kMinKey));
  const Eigen::Vector3i chi = hi.cwiseMin(Eigen::Vector3i::Constant(kMaxKey));
  if ((clo.array() > chi.array()).any()) return;
  const octomap::OcTree& tree = *impl_->tree;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(to_octree_key(clo), to_octree_key(chi)), end = tree.end_leafs_bbx(); it != end;
       ++it) {
    const int shift = static_cast<int>(depth - it.getDepth());
    const octomap::OcTreeKey k = it.getKey();
    Eigen::Vector3i base;
    for (int a = 0; a < 3; ++a) base[a] = ((static_cast<int>(k[a]) >> shift) << shift) - kKeyOffset;
    visit(base, 1 << shift, it->getLogOdds());
  }
}

std::size_t GlobalMap::leaf_count() const { return impl_->tree->getNumLeafNodes(); }
std::size_t GlobalMap::memory_bytes() const { return impl_->tree->memoryUsage(); }
void GlobalMap::prune() { impl_->tree->prune(); }
void GlobalMap::clear() { impl_->tree->clear(); }

std::string GlobalMap::bt_bytes() {
  prune();
  std::ostringstream os;
  impl_->tree->writeBinaryConst(os);
  return os.str();
}

OctomapSnapshot GlobalMap::snapshot() {
  prune();
  std::ostringstream os;
  impl_->tree->writeBinaryData(os);
  const std::string s = os.str();
  OctomapSnapshot snap;
  snap.id = impl_->tree->getTreeType();
  snap.resolution_m = impl_->tree->getResolution();
  snap.data.assign(s.begin(), s.end());
  snap.leaf_count = impl_->tree->getNumLeafNodes();
  return snap;
}

IoResult GlobalMap::save_bt(const std::string& path) {
  try {
    return write_bt_file(path);
  } catch (const std::exception& e) {
    return {false, "cannot write map to '" + path + "': " + e.what()};
  }
}

IoResult GlobalMap::write_bt_file(const std::string& path) {
  IoResult r;
  if (path.empty()) {
    r.message = "cannot write map: no path given";
    return r;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      r.message = "cannot write map to '" + path + "': " + errno_text();
      return r;
    }
    prune();
    impl_->tree->writeBinaryConst(out);
    out.flush();
    if (!out) {
      r.message = "cannot write map to '" + path + "': write failed (" + errno_text() + ")";
      out.close();
      std::remove(tmp.c_str());
      return r;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    r.message = "cannot write map to '" + path + "': " + ec.message();
    return r;
  }
  r.ok = true;
  r.message = "saved map to '" + path + "': " + std::to_string(leaf_count()) + " leaves";
  return r;
}

IoResult GlobalMap::load_bt(const std::string& path) {
  try {
    return read_bt_file(path);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc for a file larger than memory
    return {false, "cannot read map '" + path + "': " + e.what()};
  }
}

IoResult GlobalMap::read_bt_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return {false, "cannot read map '" + path + "': is a directory"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {false, "cannot read map '" + path + "': " + errno_text()};
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) return {false, "cannot read map '" + path + "': read failed"};
  return load_bt_bytes(content.str(), path);
}

IoResult GlobalMap::load_bt_bytes(const std::string& bytes, const std::string& source_name) {
  try {
    return parse_bt(bytes, source_name);
  } catch (const std::exception& e) {
    return {false, "cannot load map '" + source_name + "': " + e.what()};
  }
}

IoResult GlobalMap::parse_bt(const std::string& bytes, const std::string& source_name) {
  BtHeader header;
  const std::string problem = check_bt(bytes, &header);
  if (!problem.empty()) return {false, "cannot load map '" + source_name + "': " + problem};
  if (std::abs(header.resolution_m - impl_->config.resolution_m) > 1e-6 * impl_->config.resolution_m) {
    std::ostringstream os;
    os << "cannot load map '" << source_name << "': resolution " << header.resolution_m << " m, this map uses "
       << impl_->config.resolution_m << " m";
    return {false, os.str()};
  }
  auto tree = make_tree(impl_->config);
  std::istringstream in(bytes);
  if (!tree->readBinary(in)) return {false, "cannot load map '" + source_name + "': OctoMap rejected the data"};
  impl_->tree = std::move(tree);
  return {true, "loaded map '" + source_name + "': " + std::to_string(leaf_count()) + " leaves"};
}

}  // namespace kestrel::mapping
