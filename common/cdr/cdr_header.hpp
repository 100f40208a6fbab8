#pragma once
// The common header (idl/common.idl, SampleHeader) read straight from a sample's serialized
// bytes, without decoding the sample: what the recorder needs to index a payload it stores
// as it came off the wire, and what reads a recording back. Pure (std only): the DDS layer's
// pass-through readers and the recordings both take it from here.
//
// Every Taut type is @final and starts with `SampleHeader header`, so its plain CDR bytes are
// a 4-byte encapsulation (0x0000 big-endian CDR, 0x0001 little-endian CDR), then seq
// (uint64) and stamp_s, source_stamp_s, nav_stamp_s (float64), each 8-aligned from the end
// of the encapsulation: bytes 4..35.

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>

namespace taut::cdr {

struct CdrHeader {
  std::uint64_t seq = 0;
  double stamp_s = 0;
  double source_stamp_s = 0;
  double nav_stamp_s = 0;
};

inline constexpr std::size_t kCdrHeaderBytes = 4 + 8 * 4;

// The header of `cdr`, or nothing if the bytes are not plain CDR long enough to hold one.
inline std::optional<CdrHeader> cdr_header(std::span<const std::uint8_t> cdr) {
  if (cdr.size() < kCdrHeaderBytes || cdr[0] != 0 || cdr[1] > 1) return std::nullopt;
  const bool little = cdr[1] == 1;
  auto u64 = [&](std::size_t at) {
    std::uint64_t v = 0;
    std::memcpy(&v, cdr.data() + at, sizeof v);
    if (little != (std::endian::native == std::endian::little)) v = __builtin_bswap64(v);
    return v;
  };
  auto f64 = [&](std::size_t at) { return std::bit_cast<double>(u64(at)); };
  return CdrHeader{u64(4), f64(12), f64(20), f64(28)};
}

// Why `cdr` has no header, for a refusal count ("" when it has one).
inline std::string cdr_header_problem(std::span<const std::uint8_t> cdr) {
  if (cdr_header(cdr)) return {};
  if (cdr.size() < kCdrHeaderBytes) {
    return "payload of " + std::to_string(cdr.size()) + " bytes, shorter than a sample header (" +
           std::to_string(kCdrHeaderBytes) + ")";
  }
  return "payload encapsulation " + std::to_string(cdr[0]) + "," + std::to_string(cdr[1]) +
         " is not plain CDR (0,0 or 0,1)";
}

}  // namespace taut::cdr
