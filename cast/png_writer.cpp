#include "cast/png_writer.h"

#include <array>
#include <cstdint>
#include <stdexcept>

namespace liondance::cast::detail {

namespace {

std::uint32_t crc32(const std::string& data, std::size_t from) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = from; i < data.size(); ++i)
    c = table[(c ^ std::uint8_t(data[i])) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8)
    out.push_back(char((v >> s) & 0xFF));
}

// A chunk: length, type, data, CRC of type and data.
void chunk(std::string& png, const char* type, const std::string& data) {
  put32(png, std::uint32_t(data.size()));
  const std::size_t start = png.size();
  png.append(type, 4);
  png += data;
  put32(png, crc32(png, start));
}

}  // namespace

std::string png_bytes(const TextureImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(3) * image.width * image.height)
    throw std::invalid_argument("png: texture \"" + image.name +
                                "\" has no pixels or a wrong size");
  // Scanlines, each led by filter type 0.
  std::string raw;
  const std::size_t row = std::size_t(3) * image.width;
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    raw.append(reinterpret_cast<const char*>(image.rgb.data()) + y * row, row);
  }
  // zlib: header, stored deflate blocks (at most 65535 bytes each), Adler-32.
  std::string z = {char(0x78), char(0x01)};
  for (std::size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? 1 : 0);
    z.push_back(char(n & 0xFF)), z.push_back(char(n >> 8));
    z.push_back(char(~n & 0xFF)), z.push_back(char((~n >> 8) & 0xFF));
    z.append(raw, at, n);
    if (n == 0) break;
  }
  std::uint32_t a = 1, b = 0;
  for (char c : raw) {
    a = (a + std::uint8_t(c)) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);

  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  put32(header, std::uint32_t(image.width));
  put32(header, std::uint32_t(image.height));
  header += std::string{char(8), char(2), char(0), char(0), char(0)};  // 8-bit RGB
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  return png;
}

}  // namespace liondance::cast::detail
