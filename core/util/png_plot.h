#pragma once
// Minimal raster plots written as PNG (zlib), for command-line reports that must not need Qt:
// `partscope-cli eval coseg --set-sizes --png FILE` (thesis Fig. 4.8). Text is limited to a built-in
// 5x7 font of digits, '.', '%', '-', and capital letters, enough for tick labels and a short title.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace partscope {

class RgbImage {
 public:
  RgbImage(int width, int height, std::uint32_t background = 0xffffff);  // colours 0xRRGGBB
  int width() const { return m_w; }
  int height() const { return m_h; }
  void set(int x, int y, std::uint32_t rgb);  // ignored outside the image
  std::uint32_t at(int x, int y) const;       // Pre: inside
  void line(int x0, int y0, int x1, int y1, std::uint32_t rgb, int thickness = 1);
  void fillRect(int x, int y, int w, int h, std::uint32_t rgb);
  // Text at (x, y) = top-left, scale >= 1; unknown characters draw as blanks.
  void text(int x, int y, const std::string& s, std::uint32_t rgb, int scale = 1);
  static int textWidth(const std::string& s, int scale = 1) { return static_cast<int>(s.size()) * 6 * scale; }
  // PNG bytes (8-bit RGB, zlib-compressed).
  std::string encodePng() const;
  // Atomic write (temporary file + rename). Throws IoError.
  void writePng(const std::filesystem::path& path) const;

 private:
  int m_w, m_h;
  std::vector<std::uint8_t> m_rgb;
};

// A line plot of (x, y) points with y in [0, 100] (percent) and integer x: axes, ticks and labels.
// Pre: points sorted by x. Throws InvalidInput for no points.
RgbImage percentLinePlot(const std::vector<std::pair<int, double>>& points, const std::string& title, int width = 640,
                         int height = 400);

}  // namespace partscope
