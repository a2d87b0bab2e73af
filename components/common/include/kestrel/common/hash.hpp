// SplitMix64's finaliser (Steele, Lea and Flood 2014): spreads a packed integer key (a voxel's
// three indices, a search node's voxel and time slot) over all 64 bits, so the low bits that pick
// an open-addressing table's slot differ for neighbouring keys. The hash tables of the voxel
// filter, the depth scan and the kinodynamic search use it.
#pragma once

#include <cstdint>

namespace kestrel {

inline std::uint64_t splitmix64_mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace kestrel
