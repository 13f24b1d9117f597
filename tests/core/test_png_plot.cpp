// PNG raster plots of core/util/png_plot.h: the encoder is checked by decoding its output with
// zlib and comparing every pixel; the plot by where its curve lands.
#include <zlib.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <fstream>
#include <sstream>

#include "util/errors.h"
#include "util/png_plot.h"

using namespace partscope;

namespace {
std::uint32_t be32(const std::string& s, std::size_t pos) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[pos + k]);
  return v;
}

// Minimal decoder for what encodePng writes (one IDAT, filter 0): width, height and RGB rows.
bool decode(const std::string& png, int& w, int& h, std::vector<unsigned char>& rgb) {
  if (png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return false;
  std::size_t pos = 8;
  std::string idat;
  while (pos + 12 <= png.size()) {
    const std::uint32_t len = be32(png, pos);
    const std::string type = png.substr(pos + 4, 4);
    const std::string body = png.substr(pos + 4, 4 + len);
    if (be32(png, pos + 8 + len) !=
        crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())))
      return false;
    if (type == "IHDR") w = static_cast<int>(be32(png, pos + 8)), h = static_cast<int>(be32(png, pos + 12));
    if (type == "IDAT") idat += png.substr(pos + 8, len);
    pos += 12 + len;
  }
  std::vector<unsigned char> raw(static_cast<std::size_t>(h) * (3 * w + 1));
  uLongf n = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &n, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) !=
          Z_OK ||
      n != raw.size())
    return false;
  rgb.clear();
  for (int y = 0; y < h; ++y) {
    if (raw[static_cast<std::size_t>(y) * (3 * w + 1)] != 0) return false;
    rgb.insert(rgb.end(), raw.begin() + y * (3 * w + 1) + 1, raw.begin() + (y + 1) * (3 * w + 1));
  }
  return true;
}
}  // namespace

class TestPngPlot : public QObject {
  Q_OBJECT
 private slots:
  void encodeDecodeRoundTrip() {
    RgbImage img(7, 5, 0x102030);
    img.set(0, 0, 0xff0000);
    img.set(6, 4, 0x00ff00);
    img.line(0, 4, 6, 0, 0x0000ff);
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;
    QVERIFY(decode(img.encodePng(), w, h, rgb));
    QCOMPARE(w, 7);
    QCOMPARE(h, 5);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t p = (static_cast<std::size_t>(y) * w + x) * 3;
        const std::uint32_t c = (std::uint32_t{rgb[p]} << 16) | (std::uint32_t{rgb[p + 1]} << 8) | rgb[p + 2];
        QCOMPARE(c, img.at(x, y));
      }
    QCOMPARE(img.at(6, 0), 0x0000ffu);  // the line's end points
    QCOMPARE(img.at(0, 4), 0x0000ffu);
    QCOMPARE(img.at(3, 0), 0x102030u);  // off the line
    img.set(100, 100, 0);               // outside: ignored, no crash
    QVERIFY_THROWS_EXCEPTION(InvalidInput, RgbImage(0, 5));
  }

  void percentPlotPutsTheCurveWhereTheDataIs() {
    const RgbImage img = percentLinePlot({{2, 100.0}, {10, 0.0}}, "TEST 1.5%", 400, 300);
    // Markers are 0xc0392b squares; the first at the top-left of the plot area, the last at the
    // bottom-right (y = 100% at the top).
    int minX = 1 << 30, maxX = -1, yAtMinX = -1, yAtMaxX = -1;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x)
        if (img.at(x, y) == 0xc0392bu) {
          if (x < minX) minX = x, yAtMinX = y;
          if (x > maxX) maxX = x, yAtMaxX = y;
        }
    QVERIFY(maxX > minX + 200);
    QVERIFY(yAtMinX < yAtMaxX - 150);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, percentLinePlot({}, "x"));
  }

  void writeIsAtomicAndReadable() {
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/plot.png").toStdString();
    percentLinePlot({{2, 50.0}, {3, 60.0}}, "A").writePng(path);
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;
    QVERIFY(decode(ss.str(), w, h, rgb));
    QCOMPARE(w, 640);
    QVERIFY_THROWS_EXCEPTION(
        IoError, percentLinePlot({{2, 50.0}}, "A").writePng(dir.path().toStdString() + "/no/such/dir/p.png"));
  }
};

QTEST_GUILESS_MAIN(TestPngPlot)
#include "test_png_plot.moc"
