#pragma once
// A grid cell (ix, iy) as one 64-bit key, for hash maps of cells and of tiles.

#include <cmath>
#include <cstdint>

namespace taut::mapping {

inline std::int64_t key_of(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::int64_t>(ix) << 32) ^
         static_cast<std::int64_t>(static_cast<std::uint32_t>(iy));
}
inline std::int32_t kx(std::int64_t k) { return static_cast<std::int32_t>(k >> 32); }
inline std::int32_t ky(std::int64_t k) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(k & 0xffffffff));
}
// The cell of size `cell_m` that holds (x, y).
inline std::int64_t cell_key(double x, double y, double cell_m) {
  return key_of(static_cast<std::int32_t>(std::floor(x / cell_m)),
                static_cast<std::int32_t>(std::floor(y / cell_m)));
}

}  // namespace taut::mapping
