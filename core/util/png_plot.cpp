#include "util/png_plot.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {
// 5x7 glyphs, one byte per row, bit 4 = leftmost pixel.
const std::array<std::uint8_t, 7>* glyph(char c) {
  static const std::array<std::uint8_t, 7> digits[10] = {
      {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}, {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e},
      {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}, {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e},
      {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}, {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e},
      {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}, {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}, {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}};
  static const std::array<std::uint8_t, 7> letters[26] = {
      {0x0e, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}, {0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e},
      {0x0e, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0e}, {0x1c, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1c},
      {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f}, {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x10},
      {0x0e, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0f}, {0x11, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11},
      {0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}, {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0c},
      {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f},
      {0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11}, {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},
      {0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, {0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10},
      {0x0e, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0d}, {0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11},
      {0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e}, {0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},
      {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, {0x11, 0x11, 0x11, 0x11, 0x11, 0x0a, 0x04},
      {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0a}, {0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11},
      {0x11, 0x11, 0x0a, 0x04, 0x04, 0x04, 0x04}, {0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f}};
  static const std::array<std::uint8_t, 7> dot = {0, 0, 0, 0, 0, 0x0c, 0x0c};
  static const std::array<std::uint8_t, 7> percent = {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03};
  static const std::array<std::uint8_t, 7> minus = {0, 0, 0, 0x1f, 0, 0, 0};
  static const std::array<std::uint8_t, 7> colon = {0, 0x0c, 0x0c, 0, 0x0c, 0x0c, 0};
  if (c >= '0' && c <= '9') return &digits[c - '0'];
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  if (c >= 'A' && c <= 'Z') return &letters[c - 'A'];
  if (c == '.') return &dot;
  if (c == '%') return &percent;
  if (c == '-') return &minus;
  if (c == ':') return &colon;
  return nullptr;
}

void putU32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  putU32(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  putU32(out, static_cast<std::uint32_t>(
                  crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}
}  // namespace

RgbImage::RgbImage(int width, int height, std::uint32_t background) : m_w(width), m_h(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InvalidInput("RgbImage: size must be 1..16384 pixels per side");
  m_rgb.resize(static_cast<std::size_t>(width) * height * 3);
  fillRect(0, 0, width, height, background);
}

void RgbImage::set(int x, int y, std::uint32_t rgb) {
  if (x < 0 || y < 0 || x >= m_w || y >= m_h) return;
  std::uint8_t* p = &m_rgb[(static_cast<std::size_t>(y) * m_w + x) * 3];
  p[0] = (rgb >> 16) & 0xff, p[1] = (rgb >> 8) & 0xff, p[2] = rgb & 0xff;
}

std::uint32_t RgbImage::at(int x, int y) const {
  const std::uint8_t* p = &m_rgb[(static_cast<std::size_t>(y) * m_w + x) * 3];
  return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
}

void RgbImage::fillRect(int x, int y, int w, int h, std::uint32_t rgb) {
  for (int j = std::max(0, y); j < std::min(m_h, y + h); ++j)
    for (int i = std::max(0, x); i < std::min(m_w, x + w); ++i) set(i, j, rgb);
}

void RgbImage::line(int x0, int y0, int x1, int y1, std::uint32_t rgb, int thickness) {
  // Bresenham; thickness as a square pen.
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  const int r0 = -(thickness - 1) / 2;
  for (;;) {
    for (int a = 0; a < thickness; ++a)
      for (int b = 0; b < thickness; ++b) set(x0 + r0 + a, y0 + r0 + b, rgb);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void RgbImage::text(int x, int y, const std::string& s, std::uint32_t rgb, int scale) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto* g = glyph(s[k]);
    if (!g) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if ((*g)[row] & (0x10 >> col))
          fillRect(x + (static_cast<int>(k) * 6 + col) * scale, y + row * scale, scale, scale, rgb);
  }
}

std::string RgbImage::encodePng() const {
  std::string raw;
  raw.reserve(static_cast<std::size_t>(m_h) * (m_w * 3 + 1));
  for (int y = 0; y < m_h; ++y) {
    raw.push_back('\0');  // filter: none
    raw.append(reinterpret_cast<const char*>(&m_rgb[static_cast<std::size_t>(y) * m_w * 3]),
               static_cast<std::size_t>(m_w) * 3);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw SolverError("PNG: zlib compression failed");
  z.resize(size);
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  putU32(ihdr, static_cast<std::uint32_t>(m_w));
  putU32(ihdr, static_cast<std::uint32_t>(m_h));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bit, RGB, deflate, no filter, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

void RgbImage::writePng(const std::filesystem::path& path) const {
  const std::string bytes = encodePng();
  writeFileAtomically(
      path, [&](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }, true);
}

RgbImage percentLinePlot(const std::vector<std::pair<int, double>>& pts, const std::string& title, int W, int H) {
  if (pts.empty()) throw InvalidInput("percentLinePlot: no points");
  RgbImage img(W, H);
  const int left = 56, right = 20, top = 36, bottom = 40;
  const int pw = W - left - right, ph = H - top - bottom;
  const int xmin = pts.front().first, xmax = std::max(pts.back().first, xmin + 1);
  auto px = [&](double x) { return left + static_cast<int>(std::lround((x - xmin) / (xmax - xmin) * pw)); };
  auto py = [&](double y) {
    return top + static_cast<int>(std::lround((1.0 - std::clamp(y, 0.0, 100.0) / 100.0) * ph));
  };
  for (int t = 0; t <= 100; t += 20) {  // grid + y labels
    img.line(left, py(t), left + pw, py(t), t == 0 ? 0x000000 : 0xdddddd);
    const std::string s = std::to_string(t) + "%";
    img.text(left - 8 - RgbImage::textWidth(s, 1), py(t) - 3, s, 0x000000);
  }
  const int step = std::max(1, (xmax - xmin) / 10);
  for (int x = xmin; x <= xmax; x += step) {
    img.line(px(x), top + ph, px(x), top + ph + 5, 0x000000);
    const std::string s = std::to_string(x);
    img.text(px(x) - RgbImage::textWidth(s) / 2, top + ph + 9, s, 0x000000);
  }
  img.line(left, top, left, top + ph, 0x000000);
  img.text(left, 10, title, 0x000000, 2);
  img.text(left + pw / 2 - RgbImage::textWidth("SET SIZE") / 2, H - 14, "SET SIZE", 0x000000);
  for (std::size_t k = 1; k < pts.size(); ++k)
    img.line(px(pts[k - 1].first), py(pts[k - 1].second), px(pts[k].first), py(pts[k].second), 0x1f5fbf, 2);
  for (const auto& [x, y] : pts) img.fillRect(px(x) - 3, py(y) - 3, 7, 7, 0xc0392b);
  return img;
}

}  // namespace partscope
