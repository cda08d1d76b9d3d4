#pragma once
// A minimal PNG decoder (8-bit RGB/RGBA, non-interlaced; what Chromium
// writes) for checking screenshots in tests.
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ltlc::testing {

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  // 0xRRGGBB
};

inline std::optional<Image> read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() < 8 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return std::nullopt;
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
  };
  Image img;
  int channels = 0;
  std::string idat;
  for (std::size_t p = 8; p + 8 <= s.size();) {
    std::uint32_t len = be32(p);
    std::string type = s.substr(p + 4, 4);
    if (p + 12 + len > s.size()) return std::nullopt;
    if (type == "IHDR") {
      img.width = be32(p + 8);
      img.height = be32(p + 12);
      int depth = std::uint8_t(s[p + 16]), color = std::uint8_t(s[p + 17]);
      int interlace = std::uint8_t(s[p + 20]);
      if (depth != 8 || interlace != 0 || (color != 2 && color != 6)) return std::nullopt;
      channels = color == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      idat += s.substr(p + 8, len);
    } else if (type == "IEND") {
      break;
    }
    p += 12 + len;
  }
  if (channels == 0) return std::nullopt;
  std::size_t stride = std::size_t(img.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * img.height);
  uLongf raw_len = raw.size();
  if (uncompress(raw.data(), &raw_len, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK)
    return std::nullopt;
  std::vector<unsigned char> prev(stride, 0), cur(stride);
  img.pixels.reserve(std::size_t(img.width) * img.height);
  for (std::uint32_t y = 0; y < img.height; ++y) {
    unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* line = &raw[y * (stride + 1) + 1];
    for (std::size_t x = 0; x < stride; ++x) {
      int a = x >= std::size_t(channels) ? cur[x - channels] : 0, b = prev[x];
      int c = x >= std::size_t(channels) ? prev[x - channels] : 0;
      int v = line[x];
      switch (filter) {
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) / 2; break;
        case 4: {
          int pp = a + b - c, pa = std::abs(pp - a), pb = std::abs(pp - b), pc = std::abs(pp - c);
          v += (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: break;
      }
      cur[x] = static_cast<unsigned char>(v);
    }
    for (std::uint32_t x = 0; x < img.width; ++x) {
      const unsigned char* px = &cur[std::size_t(x) * channels];
      img.pixels.push_back((std::uint32_t(px[0]) << 16) | (std::uint32_t(px[1]) << 8) | px[2]);
    }
    prev = cur;
  }
  return img;
}

}  // namespace ltlc::testing
