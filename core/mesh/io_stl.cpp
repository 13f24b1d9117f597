// STL reader/writer: ASCII ("solid ... facet normal / outer loop / vertex ...") and binary
// (80-byte header, uint32 triangle count, 50 bytes per triangle, little endian).
//
// STL stores every triangle's corners separately; the reader welds equal corners into shared
// vertices (exact equality, or within a tolerance using a hash grid), numbering vertices by first
// appearance, so triangle i of the file stays face i. A binary file whose header happens to start
// with "solid" (many exporters write that) is still read as binary when its size is exactly
// 84 + 50 n, or when its first bytes are not text.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>

#include "mesh/mesh_io.h"
#include "mesh/text_scanner.h"

namespace partscope {

namespace {

std::uint64_t mix(std::uint64_t h) {
  // splitmix64 finaliser: cheap and spreads float bit patterns well.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

// Merges STL corners into vertices. Exact mode hashes the coordinates themselves; tolerance mode
// hashes grid cells of side tol and searches the 27 cells around a point, so each lookup is O(1)
// (representatives are pairwise farther apart than tol, so a cell holds only a few of them).
class VertexWelder {
 public:
  VertexWelder(PolygonSoup& soup, double tolerance, std::size_t expectedVertices)
      : m_soup(soup), m_tol(tolerance), m_tol2(tolerance * tolerance) {
    std::size_t cap = 1024;
    while (cap < expectedVertices * 2) cap <<= 1;
    m_slots.assign(cap, Slot{});
  }

  std::uint32_t add(double x, double y, double z) {
    // -0.0 == 0.0: give both the same bits so they hash alike.
    if (x == 0.0) x = 0.0;
    if (y == 0.0) y = 0.0;
    if (z == 0.0) z = 0.0;
    if (m_tol <= 0.0) return addExact(x, y, z);
    return addNear(x, y, z);
  }

 private:
  struct Slot {
    std::int64_t key[3] = {0, 0, 0};
    std::uint32_t head = kEmpty;  // exact: the vertex; tolerance: first vertex of the cell's chain
  };
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t newVertex(double x, double y, double z) {
    const auto id = static_cast<std::uint32_t>(m_soup.numVertices());
    m_soup.addVertex(x, y, z);
    return id;
  }
  static std::uint64_t hashKey(const std::int64_t k[3]) {
    return mix(static_cast<std::uint64_t>(k[0]) * 0x9e3779b97f4a7c15ull ^
               mix(static_cast<std::uint64_t>(k[1]) + 0x632be59bd9b4e019ull) ^ (static_cast<std::uint64_t>(k[2]) << 1));
  }
  // Finds the slot of key, or the empty slot where it would go.
  Slot& find(const std::int64_t k[3]) {
    const std::size_t mask = m_slots.size() - 1;
    std::size_t i = hashKey(k) & mask;
    for (;;) {
      Slot& s = m_slots[i];
      if (s.head == kEmpty || (s.key[0] == k[0] && s.key[1] == k[1] && s.key[2] == k[2])) return s;
      i = (i + 1) & mask;
    }
  }
  void insert(const std::int64_t k[3], std::uint32_t head) {
    Slot& s = find(k);
    if (s.head == kEmpty) ++m_used;
    std::copy(k, k + 3, s.key);
    s.head = head;
    if (m_used * 2 > m_slots.size()) grow();
  }
  void grow() {
    std::vector<Slot> old(m_slots.size() * 2);
    old.swap(m_slots);
    for (const Slot& s : old)
      if (s.head != kEmpty) find(s.key) = s;
  }

  std::uint32_t addExact(double x, double y, double z) {
    const std::int64_t k[3] = {std::bit_cast<std::int64_t>(x), std::bit_cast<std::int64_t>(y),
                               std::bit_cast<std::int64_t>(z)};
    const Slot& s = find(k);
    if (s.head != kEmpty) return s.head;
    const std::uint32_t id = newVertex(x, y, z);
    insert(k, id);
    return id;
  }

  static std::int64_t cellOf(double v, double tol) {
    // Clamped so that absurd coordinate/tolerance ratios stay defined; clamping only crowds the
    // outermost cells, the distance test stays exact.
    const double c = std::floor(v / tol);
    return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
  }
  std::uint32_t addNear(double x, double y, double z) {
    const std::int64_t c[3] = {cellOf(x, m_tol), cellOf(y, m_tol), cellOf(z, m_tol)};
    std::uint32_t best = kEmpty;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int64_t k[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          for (std::uint32_t v = find(k).head; v != kEmpty; v = m_next[v]) {
            const double* p = m_soup.positions.data() + static_cast<std::size_t>(v) * 3;
            const double ddx = p[0] - x, ddy = p[1] - y, ddz = p[2] - z;
            // The lowest id within tolerance wins, so the result does not depend on cell order.
            if (ddx * ddx + ddy * ddy + ddz * ddz <= m_tol2 && v < best) best = v;
          }
        }
    if (best != kEmpty) return best;
    const std::uint32_t id = newVertex(x, y, z);
    Slot& s = find(c);
    const std::uint32_t head = s.head;
    m_next.push_back(head);  // chain: new vertex first, then the cell's previous ones
    insert(c, id);
    return id;
  }

  PolygonSoup& m_soup;
  double m_tol, m_tol2;
  std::vector<Slot> m_slots;
  std::size_t m_used = 0;
  std::vector<std::uint32_t> m_next;  // tolerance mode: next vertex in the same cell
};

float readFloatLE(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return std::bit_cast<float>(u);
}
std::uint32_t readU32LE(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return u;
}

PolygonSoup parseBinaryStl(std::string_view data, const std::string& file, double tol) {
  if (data.size() < 84)
    throw IoError(file, "binary STL shorter than its 84-byte header", -1, static_cast<std::int64_t>(data.size()));
  const std::uint64_t n = readU32LE(data.data() + 80);
  if (84 + 50 * n > data.size())
    throw IoError(file,
                  "binary STL header claims " + std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) +
                      " bytes) but the file has " + std::to_string(data.size()) +
                      " bytes (truncated, or not an STL file)",
                  -1, 80);
  PolygonSoup soup;
  soup.polygonIndices.reserve(static_cast<std::size_t>(n) * 3);
  soup.polygonOffsets.reserve(static_cast<std::size_t>(n) + 1);
  soup.positions.reserve(static_cast<std::size_t>(n / 2 + 3) * 3);  // closed meshes: V ~ F/2
  VertexWelder weld(soup, tol, static_cast<std::size_t>(n / 2 + 3));
  const char* p = data.data() + 84;
  for (std::uint64_t t = 0; t < n; ++t, p += 50) {
    // Normals (first 12 bytes) are ignored: they are recomputed, and some exporters write NaN.
    for (int k = 0; k < 3; ++k) {
      const char* q = p + 12 + 12 * k;
      const double x = readFloatLE(q), y = readFloatLE(q + 4), z = readFloatLE(q + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw IoError(file, "triangle " + std::to_string(t) + " has a non-finite coordinate", -1,
                      static_cast<std::int64_t>(q - data.data()));
      soup.polygonIndices.push_back(weld.add(x, y, z));
    }
    soup.closePolygon();
  }
  return soup;
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char c = a[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != b[i]) return false;
  }
  return true;
}

PolygonSoup parseAsciiStl(std::string_view data, const std::string& file, double tol) {
  TextScanner s(data, file, '\0');
  PolygonSoup soup;
  // A facet takes at least ~100 bytes of text; reserve from that (never more than the file).
  const std::size_t guess = data.size() / 128 + 16;
  soup.polygonIndices.reserve(guess * 3);
  soup.positions.reserve((guess / 2 + 3) * 3);
  VertexWelder weld(soup, tol, guess / 2 + 3);
  auto expect = [&](std::string_view word) {
    const std::string_view t = s.token();
    if (t.empty()) s.fail("file ends where '" + std::string(word) + "' was expected");
    if (!equalsNoCase(t, word))
      s.fail("expected '" + std::string(word) + "', found '" + std::string(t.substr(0, 40)) + "'");
  };
  expect("solid");
  s.skipLine();  // solid name
  bool inSolid = true;
  for (;;) {
    const std::string_view t = s.token();
    if (t.empty()) {
      if (inSolid) s.fail("file ends inside a solid (no endsolid)");
      break;
    }
    if (!inSolid) {
      if (!equalsNoCase(t, "solid"))
        s.fail("expected 'solid' after 'endsolid', found '" + std::string(t.substr(0, 40)) + "'");
      inSolid = true;
      s.skipLine();
      continue;
    }
    if (equalsNoCase(t, "endsolid")) {
      inSolid = false;
      s.skipLine();
      continue;
    }
    if (!equalsNoCase(t, "facet"))
      s.fail("expected 'facet' or 'endsolid', found '" + std::string(t.substr(0, 40)) + "'");
    s.skipLine();  // "normal nx ny nz": recomputed from the corners
    expect("outer");
    expect("loop");
    std::size_t corners = 0;
    for (;;) {
      const std::string_view w = s.token();
      if (w.empty()) s.fail("file ends inside a facet");
      if (equalsNoCase(w, "endloop")) break;
      if (!equalsNoCase(w, "vertex"))
        s.fail("expected 'vertex' or 'endloop', found '" + std::string(w.substr(0, 40)) + "'");
      double c[3];
      for (double& v : c) {
        if (!s.moreOnLine()) s.fail("vertex line needs 3 coordinates");
        v = s.parseDouble(s.rawToken(), "vertex coordinate");
      }
      soup.polygonIndices.push_back(weld.add(c[0], c[1], c[2]));
      ++corners;
    }
    if (corners < 3) s.fail("facet has " + std::to_string(corners) + " vertices (at least 3 needed)");
    if (soup.polygonIndices.size() > std::numeric_limits<std::uint32_t>::max() / 2) s.fail("too many facets");
    soup.closePolygon();
    expect("endfacet");
  }
  return soup;
}

void appendNumber(std::string& out, double v, int precision) {
  char buf[64];
  const auto r = precision >= 17
                     ? std::to_chars(buf, buf + sizeof buf, v)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, std::max(precision, 1));
  out.append(buf, r.ptr);
}
void putFloat(std::string& out, double v) {
  std::uint32_t u = std::bit_cast<std::uint32_t>(static_cast<float>(v));
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  char b[4];
  std::memcpy(b, &u, 4);
  out.append(b, 4);
}

}  // namespace

PolygonSoup parseStl(std::string_view data, const std::string& fileName, double weldTolerance) {
  if (!(weldTolerance >= 0.0) || !std::isfinite(weldTolerance))
    throw IoError(fileName, "STL weld tolerance must be finite and >= 0 (got " + std::to_string(weldTolerance) + ")");
  if (data.size() >= 84 && 84 + 50 * static_cast<std::uint64_t>(readU32LE(data.data() + 80)) == data.size())
    return parseBinaryStl(data, fileName, weldTolerance);
  std::size_t i = 0;
  while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  const bool saysSolid = data.size() - i >= 5 && equalsNoCase(data.substr(i, 5), "solid");
  // Text never contains NUL bytes; binary headers usually are NUL padded.
  const bool hasNul = data.substr(0, std::min<std::size_t>(data.size(), 84)).find('\0') != std::string_view::npos;
  if (saysSolid && !hasNul) return parseAsciiStl(data, fileName, weldTolerance);
  if (data.size() < 84)
    throw IoError(fileName, "neither an ASCII STL (no 'solid') nor a binary STL (shorter than 84 bytes)");
  return parseBinaryStl(data, fileName, weldTolerance);
}

namespace detail {
void writeStl(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options) {
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  const auto& N = mesh.faceNormals();
  const auto m = static_cast<std::size_t>(mesh.numFaces());
  std::string buf;
  buf.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (force || buf.size() > (1u << 20) - 1024) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };
  if (options.binary) {
    if (m > std::numeric_limits<std::uint32_t>::max()) throw IoError("", "too many faces for binary STL");
    // The header must not start with "solid", or naive readers take the file for ASCII.
    std::string header = "binary STL written by PartScope";
    header.resize(80, ' ');
    buf += header;
    const auto n = static_cast<std::uint32_t>(m);
    char c[4];
    std::uint32_t le = n;
    if constexpr (std::endian::native == std::endian::big) le = __builtin_bswap32(le);
    std::memcpy(c, &le, 4);
    buf.append(c, 4);
    for (std::size_t f = 0; f < m; ++f) {
      const auto fi = static_cast<Eigen::Index>(f);
      for (int k = 0; k < 3; ++k) putFloat(buf, N(fi, k));
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) putFloat(buf, V(F(fi, j), k));
      buf.append(2, '\0');
      flush(false);
    }
  } else {
    buf += "solid partscope\n";
    for (std::size_t f = 0; f < m; ++f) {
      const auto fi = static_cast<Eigen::Index>(f);
      buf += "facet normal";
      for (int k = 0; k < 3; ++k) {
        buf += ' ';
        appendNumber(buf, N(fi, k), options.precision);
      }
      buf += "\n  outer loop\n";
      for (int j = 0; j < 3; ++j) {
        buf += "    vertex";
        for (int k = 0; k < 3; ++k) {
          buf += ' ';
          appendNumber(buf, V(F(fi, j), k), options.precision);
        }
        buf += '\n';
      }
      buf += "  endloop\nendfacet\n";
      flush(false);
    }
    buf += "endsolid partscope\n";
  }
  flush(true);
}
}  // namespace detail

}  // namespace partscope
