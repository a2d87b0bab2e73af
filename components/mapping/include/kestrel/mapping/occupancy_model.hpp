// The per-voxel occupancy update shared by the dense local map and the global OctoMap, so that
// both agree on what is occupied (map server issue, item 1). Hit/miss log-odds with clamping,
// exactly as octomap::OccupancyOcTreeBase::updateNodeLogOdds computes it in float: a new cell
// starts at log-odds 0 (p = 0.5), each scan adds l_hit or l_miss once, the sum is clamped to
// [l_min, l_max], and a cell is occupied when its log-odds >= l_threshold (OctoMap's rule).
#pragma once

#include <cmath>

namespace kestrel::mapping {

// Probabilities in (0, 1). Defaults are OctoMap's (see config/map.yaml for the reasoning).
struct OccupancyParams {
  double prob_hit = 0.7;             // P(occupied | end point in the cell)
  double prob_miss = 0.4;            // P(occupied | ray passes through the cell)
  double clamp_min = 0.12;           // lower clamping bound
  double clamp_max = 0.97;           // upper clamping bound
  double occupied_threshold = 0.5;   // occupied when P >= this
  // Throws std::invalid_argument naming the field unless
  // 0 < prob_miss < 0.5 < prob_hit < 1 and 0 < clamp_min < occupied_threshold < clamp_max < 1.
  void validate() const;
};

// OctoMap's float log-odds of a probability.
inline float logodds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

class LogOddsModel {
 public:
  explicit LogOddsModel(const OccupancyParams& p)
      : hit_(logodds(p.prob_hit)),
        miss_(logodds(p.prob_miss)),
        min_(logodds(p.clamp_min)),
        max_(logodds(p.clamp_max)),
        threshold_(logodds(p.occupied_threshold)) {}

  float hit() const { return hit_; }
  float miss() const { return miss_; }
  float min() const { return min_; }
  float max() const { return max_; }
  float threshold() const { return threshold_; }

  // value + delta, clamped; `value` is 0 for a cell never seen before.
  float updated(float value, float delta) const {
    value += delta;
    if (value < min_) return min_;
    if (value > max_) return max_;
    return value;
  }
  bool occupied(float value) const { return value >= threshold_; }

 private:
  float hit_, miss_, min_, max_, threshold_;
};

}  // namespace kestrel::mapping
