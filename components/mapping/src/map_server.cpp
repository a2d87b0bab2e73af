#include "kestrel/mapping/map_server.hpp"

#include <algorithm>
#include <vector>

#include "refree_cells.hpp"

namespace kestrel::mapping {
namespace {

// The cells of box `n` that are not in box `o`, as up to six disjoint boxes.
std::vector<KeyBox> box_difference(const KeyBox& n, const KeyBox& o) {
  std::vector<KeyBox> out;
  KeyBox rest = n;
  for (int a = 0; a < 3; ++a) {
    if (rest.lo[a] < o.lo[a]) {
      KeyBox slab = rest;
      slab.hi[a] = std::min(rest.hi[a], o.lo[a] - 1);
      out.push_back(slab);
      rest.lo[a] = o.lo[a];
    }
    if (rest.hi[a] > o.hi[a]) {
      KeyBox slab = rest;
      slab.lo[a] = std::max(rest.lo[a], o.hi[a] + 1);
      out.push_back(slab);
      rest.hi[a] = o.hi[a];
    }
    if (rest.lo[a] > rest.hi[a]) break;  // no overlap: the slabs cover all of n
  }
  return out;
}

}  // namespace

MapServer::MapServer(const MapServerConfig& config)
    : config_(config), local_(config.local) {
  config_.global.validate();
  global_ = std::make_unique<AsyncGlobalMap>(GlobalMap(config_.global), config_.max_queued_scans, config_.refree);
}

MapServer::~MapServer() = default;

IoResult MapServer::load_prior() {
  if (config_.prior_map_path.empty()) return {true, "no prior map configured"};
  auto prior = std::make_unique<GlobalMap>(config_.global);
  const IoResult r = prior->load_bt(config_.prior_map_path);
  if (!r.ok) return r;
  const std::string bytes = prior->bt_bytes();
  const std::string name = config_.prior_map_path;
  IoResult loaded = global_->run([bytes, name](GlobalMap& m) { return m.load_bt_bytes(bytes, name); }).get();
  if (!loaded.ok) return loaded;
  prior_ = std::move(prior);
  seed_from_prior(local_.origin_key(), /*whole_grid=*/true);
  return r;
}

void MapServer::seed_from_prior(const Eigen::Vector3i& old_origin_key, bool whole_grid) {
  if (!prior_) return;
  const Eigen::Vector3i last = local_.size() - Eigen::Vector3i::Ones();
  const KeyBox now{local_.origin_key(), local_.origin_key() + last};
  const std::vector<KeyBox> boxes =
      whole_grid ? std::vector<KeyBox>{now} : box_difference(now, KeyBox{old_origin_key, old_origin_key + last});
  for (const KeyBox& box : boxes) {
    prior_->for_each_leaf(box.lo, box.hi, [&](const Eigen::Vector3i& base, int edge, float value) {
      const Eigen::Vector3i lo = base.cwiseMax(box.lo);
      const Eigen::Vector3i hi = (base + Eigen::Vector3i::Constant(edge - 1)).cwiseMin(box.hi);
      for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int x = lo.x(); x <= hi.x(); ++x) {
            const Eigen::Vector3i k(x, y, z);
            if (local_.log_odds(k) == LocalOccupancyMap::kUnknown) local_.set_log_odds(k, value);
          }
    });
  }
}

void MapServer::on_odometry(const Eigen::Vector3d& position_m) {
  if (!position_m.allFinite()) return;
  const Eigen::Vector3i old_origin = local_.origin_key();
  if (!have_odometry_) {
    local_.center_on(position_m);
    have_odometry_ = true;
    seed_from_prior(old_origin, /*whole_grid=*/true);
    return;
  }
  if (local_.recenter(position_m)) {
    ++counters_.recenters;
    seed_from_prior(old_origin, /*whole_grid=*/false);
  }
}

ScanResult MapServer::on_scan(std::shared_ptr<const Scan> scan) {
  ++counters_.scans;
  if (!scan) {
    ++counters_.scans_refused;
    ScanResult r;
    r.refusal = "no scan (null pointer)";
    return r;
  }
  const ScanResult r = local_.integrate(*scan);
  if (!r.accepted) ++counters_.scans_refused;
  counters_.points_invalid += r.invalid;
  last_scan_frame_ = scan->frame_index;
  global_->submit(std::move(scan));  // the octree has its own, wider bounds
  if (pending_ && pending_->frame_index <= *last_scan_frame_) {
    apply_refree(pending_);
    pending_.reset();
  }
  return r;
}

std::optional<RefreeResult> MapServer::on_obstacles(std::shared_ptr<const ObstacleList> obstacles) {
  if (!obstacles) return std::nullopt;
  ++counters_.obstacle_lists;
  if (last_scan_frame_ && obstacles->frame_index <= *last_scan_frame_) return apply_refree(obstacles);
  if (pending_) ++counters_.obstacle_lists_superseded;
  pending_ = std::move(obstacles);
  return std::nullopt;
}

RefreeResult MapServer::apply_refree(const std::shared_ptr<const ObstacleList>& list) {
  const RefreeResult r = local_.refree(*list, config_.refree);
  counters_.refree_obstacles += r.dynamic_applied;
  global_->submit(list);
  return r;
}

LocalGrid MapServer::local_grid() const { return local_.to_local_grid(); }

std::future<OctomapSnapshot> MapServer::octomap_snapshot() { return global_->snapshot(); }

std::future<IoResult> MapServer::save(const std::string& path) {
  const std::string target = path.empty() ? config_.save_path : path;
  if (target.empty()) {
    std::promise<IoResult> p;
    p.set_value({false, "cannot write map: no path given and persistence.save_path is empty"});
    return p.get_future();
  }
  return global_->save_bt(target);
}

void MapServer::save_async(const std::string& path, std::function<void(const IoResult&)> done) {
  const std::string target = path.empty() ? config_.save_path : path;
  if (target.empty()) {
    done({false, "cannot write map: no path given and persistence.save_path is empty"});
    return;
  }
  global_->run([target, done = std::move(done)](GlobalMap& m) {
    const IoResult r = m.save_bt(target);
    done(r);
    return r.ok;
  });
}

void MapServer::clear() {
  local_.clear();
  global_->clear();
  prior_.reset();
  pending_.reset();
}

IoResult MapServer::shutdown() {
  global_->flush();
  if (!config_.save_on_exit) return {true, "save_on_exit is off: map not saved"};
  return save().get();
}

MapServerCounters MapServer::counters() const {
  MapServerCounters c;
  c.scans = counters_.scans;
  c.scans_refused = counters_.scans_refused;
  c.points_invalid = counters_.points_invalid;
  c.obstacle_lists = counters_.obstacle_lists;
  c.obstacle_lists_superseded = counters_.obstacle_lists_superseded;
  c.refree_obstacles = counters_.refree_obstacles;
  c.recenters = counters_.recenters;
  return c;
}

}  // namespace kestrel::mapping
