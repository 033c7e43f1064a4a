// A PNG whose header claims a size its data does not have: what an untrusted file may hold.
#pragma once

#include <cstdint>
#include <string>

namespace polywall::testing {

// CRC-32 of the PNG specification (ISO 3309), bit by bit: slow, short, and independent of libpng.
inline std::uint32_t png_crc(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

inline std::string big_endian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

inline std::string png_chunk(const std::string& type, const std::string& data) {
  return big_endian(static_cast<std::uint32_t>(data.size())) + type + data + big_endian(png_crc(type + data));
}

// Signature, an IHDR of width x height 8-bit RGBA with correct CRCs, an IDAT holding an empty zlib stream,
// and IEND: a reader sees the claimed size before any pixel data, and never finds the rows.
inline std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = big_endian(width) + big_endian(height) + std::string("\x08\x06\x00\x00\x00", 5);
  const std::string empty_zlib("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", empty_zlib) +
         png_chunk("IEND", "");
}

}  // namespace polywall::testing
