// A set of cell keys for de-duplicating one scan's updates in the global map (private):
// open addressing with linear probing; clear() is O(1) (a generation counter), so the table
// is allocated once and reused for every scan.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace kestrel::mapping {

class KeySet {
 public:
  explicit KeySet(int log2_capacity = 18) { resize(log2_capacity); }

  void clear() {
    size_ = 0;
    if (++generation_ == 0) {  // wrapped: forget every slot once
      std::fill(generations_.begin(), generations_.end(), 0);
      generation_ = 1;
    }
  }
  // True if `key` was not in the set (it is now).
  bool insert(std::uint64_t key) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t slot = hash(key);
    while (generations_[slot] == generation_) {
      if (keys_[slot] == key) return false;
      slot = (slot + 1) & mask_;
    }
    generations_[slot] = generation_;
    keys_[slot] = key;
    ++size_;
    return true;
  }
  std::size_t size() const { return size_; }

 private:
  std::size_t hash(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - log2_capacity_));
  }
  void resize(int log2_capacity) {
    log2_capacity_ = log2_capacity;
    keys_.assign(std::size_t{1} << log2_capacity, 0);
    generations_.assign(std::size_t{1} << log2_capacity, 0);
    mask_ = keys_.size() - 1;
    generation_ = 1;
    size_ = 0;
  }
  void grow() {
    std::vector<std::uint64_t> old_keys;
    old_keys.reserve(size_);
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (generations_[i] == generation_) old_keys.push_back(keys_[i]);
    }
    resize(log2_capacity_ + 1);
    for (std::uint64_t k : old_keys) insert(k);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> generations_;
  std::uint32_t generation_ = 1;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;
  int log2_capacity_ = 0;
};

}  // namespace kestrel::mapping
