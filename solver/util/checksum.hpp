// The checksum of a file's bytes: CRC-32 (ISO 3309, zlib's crc32), which
// detects every burst error up to 32 bits and any odd number of flipped
// bits; a random change goes unnoticed with probability 2^-32.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string_view>

namespace bubblebed {

inline std::uint32_t crc32_of(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes lengths as uInt: feed blocks of at most 1 GiB
  constexpr std::size_t kBlock = std::size_t{1} << 30;
  for (std::size_t at = 0; at < bytes.size(); at += kBlock) {
    const std::size_t n = std::min(kBlock, bytes.size() - at);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uInt>(n));
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace bubblebed
