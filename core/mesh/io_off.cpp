// OFF reader/writer. Accepts OFF/COFF/NOFF/CNOFF/STOFF headers, "OFF" glued to the counts
// ("OFF1234 5678 0"), comments (#) and blank lines anywhere, per-vertex extras (normals, colours,
// texture coordinates) and per-face colours after the index list, and polygons of any size.
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "mesh/mesh_io.h"
#include "mesh/text_scanner.h"

namespace partscope {

PolygonSoup parseOff(std::string_view data, const std::string& fileName) {
  TextScanner s(data, fileName);
  if (!s.skipSpace()) s.fail("empty file: expected an OFF header");
  // Header keyword: [ST][C][N][4][n]OFF, possibly glued to the first count.
  const std::size_t start = s.position();
  std::string_view word = s.rawToken();
  const std::size_t offAt = word.find("OFF");
  bool hasColour = false, hasNormal = false, hasTexture = false;
  if (offAt != std::string_view::npos && offAt <= 4) {
    const std::string_view prefix = word.substr(0, offAt);
    for (char c : prefix) {
      if (c == 'C')
        hasColour = true;
      else if (c == 'N')
        hasNormal = true;
      else if (c == 'S' || c == 'T')
        hasTexture = true;
      else if (c == '4')
        s.fail("4D OFF files are not supported");
      else
        s.fail("unknown OFF header '" + std::string(word.substr(0, 20)) + "'");
    }
    if (word.size() > offAt + 3) {
      if (word.substr(offAt + 3, 1) == "n") s.fail("nOFF (n-dimensional) files are not supported");
      s.setPosition(start + offAt + 3);  // counts glued to the keyword
    }
  } else {
    s.fail("missing OFF header (file starts with '" + std::string(word.substr(0, 20)) + "')");
  }
  const std::int64_t nv = s.readInt("vertex count");
  const std::int64_t nf = s.readInt("face count");
  if (s.moreOnLine()) s.readInt("edge count");
  if (nv < 0 || nf < 0) s.fail("negative element count in header");
  const std::size_t left = data.size() - s.position();
  detail::checkClaimedCount(static_cast<std::uint64_t>(nv), left, 6, "vertices", fileName);
  detail::checkClaimedCount(static_cast<std::uint64_t>(nf), left, 4, "faces", fileName);

  PolygonSoup soup;
  soup.positions.reserve(static_cast<std::size_t>(nv) * 3);
  for (std::int64_t v = 0; v < nv; ++v) {
    if (!s.skipSpace()) s.fail("file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
    const double x = s.readDouble("vertex x"), y = s.readDouble("vertex y"), z = s.readDouble("vertex z");
    soup.addVertex(x, y, z);
    (void)hasColour;
    (void)hasNormal;
    (void)hasTexture;
    s.skipLine();  // normals / colours / texture coordinates are not used
  }
  soup.polygonOffsets.reserve(static_cast<std::size_t>(nf) + 1);
  soup.polygonIndices.reserve(static_cast<std::size_t>(nf) * 3);
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!s.skipSpace()) s.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const std::int64_t k = s.readInt("polygon size");
    if (k < 3) s.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " corners (at least 3 needed)");
    if (static_cast<std::uint64_t>(k) > data.size())
      s.fail("face " + std::to_string(f) + " claims " + std::to_string(k) + " corners");
    for (std::int64_t i = 0; i < k; ++i) {
      if (!s.moreOnLine())
        s.fail("face " + std::to_string(f) + " ends after " + std::to_string(i) + " of " + std::to_string(k) +
               " indices");
      const std::int64_t idx = s.parseInt(s.rawToken(), "vertex index");
      if (idx < 0 || idx >= nv)
        s.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) + " (there are " +
               std::to_string(nv) + ")");
      soup.polygonIndices.push_back(static_cast<std::uint32_t>(idx));
    }
    soup.closePolygon();
    // Optional face colour: 3 or 4 numbers, integers 0-255 or floats 0-1.
    if (s.moreOnLine()) {
      double c[4] = {0, 0, 0, 1};
      int n = 0;
      bool isFloat = false;
      while (n < 4 && s.moreOnLine()) {
        const std::string_view t = s.rawToken();
        isFloat = isFloat || t.find('.') != std::string_view::npos;
        c[n++] = s.parseDouble(t, "face colour");
      }
      if (n >= 3) {
        if (soup.polygonColours.size() < static_cast<std::size_t>(f))
          soup.polygonColours.resize(static_cast<std::size_t>(f), Rgb{200, 200, 200});
        Rgb rgb;
        for (int i = 0; i < 3; ++i)
          rgb[i] = static_cast<std::uint8_t>(std::clamp(isFloat ? c[i] * 255.0 + 0.5 : c[i], 0.0, 255.0));
        soup.polygonColours.push_back(rgb);
      }
    }
    s.skipLine();
  }
  if (!soup.polygonColours.empty()) soup.polygonColours.resize(soup.numPolygons(), Rgb{200, 200, 200});
  return soup;
}

namespace detail {
void writeOff(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options) {
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  const bool colours = options.faceColours && options.faceColours->size() == static_cast<std::size_t>(mesh.numFaces());
  out << "OFF\n" << mesh.numVertices() << ' ' << mesh.numFaces() << " 0\n";
  out << std::setprecision(options.precision);
  for (int v = 0; v < mesh.numVertices(); ++v) out << V(v, 0) << ' ' << V(v, 1) << ' ' << V(v, 2) << '\n';
  for (int f = 0; f < mesh.numFaces(); ++f) {
    out << "3 " << F(f, 0) << ' ' << F(f, 1) << ' ' << F(f, 2);
    if (colours) {
      const Rgb& c = (*options.faceColours)[static_cast<std::size_t>(f)];
      out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]);
    }
    out << '\n';
  }
}
}  // namespace detail

}  // namespace partscope
