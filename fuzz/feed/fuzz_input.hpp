#pragma once
// libFuzzer's bytes as the text the readers take, and the CRC-32 trailer of the binary formats.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "util/binary_io.hpp"

namespace ecosim::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Policy files and checkpoints end in a CRC-32 of everything before it; random bytes would almost
// never match it, so the fuzz input is the file without its checksum and the feed appends it.
// (The checksum test itself is in tests/policy/policy_file_test.cpp.)
inline std::string with_crc32(std::string_view body) {
  std::string out(body);
  const std::uint32_t crc = crc32_of(body.data(), body.size());
  char bytes[sizeof crc];
  std::memcpy(bytes, &crc, sizeof crc);  // little-endian, as ByteWriter writes it
  out.append(bytes, sizeof crc);
  return out;
}

}  // namespace ecosim::fuzz
