// Wavefront OBJ reader/writer (geometry only).
//
// Reads `v` and `f` (corners as v, v/vt, v/vt/vn or v//vn; negative indices count back from the
// last vertex defined so far), polygons of any size, and `g`/`o` statements as per-polygon labels
// (label ids in order of first appearance; faces before any group, and the groups the writer uses
// for unlabelled faces, are -1). Every other statement (vt, vn, vp, usemtl, mtllib, s, l, p, free
// form geometry, ...) is ignored. The writer emits one `g` line each time the label changes, after
// declaring every label name once in id order, so reading back gives the same ids and face order.
#include <algorithm>
#include <charconv>
#include <limits>
#include <ostream>
#include <unordered_map>

#include "mesh/mesh_io.h"
#include "mesh/text_scanner.h"

namespace partscope {

namespace {
// Group names the writer uses for faces without a label; read back as -1.
constexpr std::string_view kUnlabelledGroup = "unlabelled";

bool isKeywordChar(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

void appendNumber(std::string& out, double v, int precision) {
  char buf[64];
  const auto r = precision >= 17
                     ? std::to_chars(buf, buf + sizeof buf, v)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, std::max(precision, 1));
  out.append(buf, r.ptr);
}
void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
// OBJ group names end at whitespace: the writer replaces it so the name reads back whole.
std::string groupName(std::string name) {
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#') c = '_';
  return name;
}
}  // namespace

PolygonSoup parseObj(std::string_view data, const std::string& fileName) {
  TextScanner s(data, fileName);
  PolygonSoup soup;
  std::unordered_map<std::string, int> groupIds;
  int currentLabel = -1;
  bool anyGroup = false;
  // Positive indices may refer to vertices defined later in the file (some exporters write
  // faces first); the largest such index is checked once all vertices are known.
  std::uint64_t maxForwardIndex = 0;
  std::size_t maxForwardLine = 0;
  // Cheap upper bound for reserving: a vertex line has at least 8 bytes ("v 0 0 0\n").
  soup.positions.reserve(std::min<std::size_t>(data.size() / 8, 1u << 20) * 3);

  while (s.skipSpace()) {
    const std::size_t start = s.position();
    const std::string_view kw = s.rawToken();
    if (kw == "v") {
      double xyz[3];
      for (double& c : xyz) {
        if (!s.moreOnLine()) s.fail("vertex line needs 3 coordinates");
        c = s.parseDouble(s.rawToken(), "vertex coordinate");
      }
      soup.addVertex(xyz[0], xyz[1], xyz[2]);
      s.skipLine();  // optional w or per-vertex colour
    } else if (kw == "f") {
      const std::size_t first = soup.polygonIndices.size();
      const auto nv = static_cast<std::int64_t>(soup.numVertices());
      while (s.moreOnLine()) {
        const std::string_view corner = s.rawToken();
        // The vertex index is the part before the first '/'; vt/vn indices are ignored but must
        // be numbers (or empty, as in v//vn).
        const std::size_t slash = corner.find('/');
        const std::string_view vpart = corner.substr(0, slash);
        if (slash != std::string_view::npos) {
          std::string_view rest = corner.substr(slash + 1);
          int parts = 1;
          while (!rest.empty()) {
            const std::size_t next = rest.find('/');
            const std::string_view p = rest.substr(0, next);
            if (!p.empty()) s.parseInt(p, "texture/normal index");
            if (next == std::string_view::npos) break;
            rest = rest.substr(next + 1);
            if (++parts > 2) s.fail("face corner '" + std::string(corner.substr(0, 40)) + "' has too many '/'");
          }
        }
        if (vpart.empty()) s.fail("face corner '" + std::string(corner.substr(0, 40)) + "' has no vertex index");
        const std::int64_t idx = s.parseInt(vpart, "vertex index");
        std::int64_t zeroBased = 0;
        if (idx > 0) {
          zeroBased = idx - 1;
          if (idx > nv && static_cast<std::uint64_t>(idx) > maxForwardIndex) {
            maxForwardIndex = static_cast<std::uint64_t>(idx);
            maxForwardLine = s.line();
          }
          if (zeroBased > std::numeric_limits<std::uint32_t>::max() - 1)
            s.fail("vertex index " + std::to_string(idx) + " is too large");
        } else if (idx < 0) {
          zeroBased = nv + idx;
          if (zeroBased < 0)
            s.fail("relative vertex index " + std::to_string(idx) + " reaches before the first vertex (" +
                   std::to_string(nv) + " defined so far)");
        } else {
          s.fail("vertex index 0 (OBJ indices start at 1)");
        }
        soup.polygonIndices.push_back(static_cast<std::uint32_t>(zeroBased));
      }
      const std::size_t corners = soup.polygonIndices.size() - first;
      if (corners < 3) s.fail("face has " + std::to_string(corners) + " corners (at least 3 needed)");
      if (soup.polygonIndices.size() > std::numeric_limits<std::uint32_t>::max()) s.fail("too many face corners");
      soup.closePolygon();
      if (anyGroup) soup.polygonLabels.push_back(currentLabel);
      s.skipLine();
    } else if (kw == "g" || kw == "o") {
      std::string_view name = s.moreOnLine() ? s.restOfLine() : std::string_view{};
      if (const std::size_t hash = name.find('#'); hash != std::string_view::npos) name = name.substr(0, hash);
      while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
      if (name.empty() || name == kUnlabelledGroup) {
        currentLabel = -1;
      } else {
        const auto [it, added] = groupIds.try_emplace(std::string(name), static_cast<int>(soup.labelNames.size()));
        if (added) soup.labelNames.emplace_back(name);
        currentLabel = it->second;
      }
      if (!anyGroup) {
        anyGroup = true;
        soup.polygonLabels.assign(soup.numPolygons(), -1);  // faces before any group
      }
      s.skipLine();
    } else if (!kw.empty() && isKeywordChar(kw[0])) {
      s.skipLine();  // vt, vn, usemtl, mtllib, s, l, p, curv, ... : not geometry we use
    } else {
      s.setPosition(start);
      s.fail("unexpected text '" + std::string(kw.substr(0, 20)) + "' (not an OBJ statement)");
    }
  }
  if (maxForwardIndex > soup.numVertices())
    throw IoError(fileName,
                  "face refers to vertex " + std::to_string(maxForwardIndex) + " (there are " +
                      std::to_string(soup.numVertices()) + ")",
                  static_cast<std::int64_t>(maxForwardLine));
  return soup;
}

namespace detail {
void writeObj(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options) {
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  const auto m = static_cast<std::size_t>(mesh.numFaces());
  const std::vector<int>* labels = options.faceLabels && options.faceLabels->size() == m ? options.faceLabels : nullptr;
  std::string buf;
  buf.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (force || buf.size() > (1u << 20) - 512) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };
  buf += "# written by PartScope\n";
  std::vector<std::string> names;
  if (labels) {
    int maxId = -1;
    for (int l : *labels) maxId = std::max(maxId, l);
    const int count = std::max<int>(maxId + 1, options.labelNames ? static_cast<int>(options.labelNames->size()) : 0);
    for (int k = 0; k < count; ++k) {
      std::string n;
      if (options.labelNames && k < static_cast<int>(options.labelNames->size()))
        n = groupName((*options.labelNames)[static_cast<std::size_t>(k)]);
      // Empty, reserved or repeated names would merge or drop labels on reading: fall back.
      const bool clash = n.empty() || n == kUnlabelledGroup || std::find(names.begin(), names.end(), n) != names.end();
      if (clash) n = "label" + std::to_string(k);
      names.push_back(n);
    }
    // Declare every group once, in id order, so a reader numbering groups by first appearance
    // gives back the same ids (including labels with no faces).
    buf += "# label groups in id order\n";
    for (const std::string& n : names) buf += "g " + n + "\n";
    buf += "g " + std::string(kUnlabelledGroup) + "\n";
  }
  for (int v = 0; v < mesh.numVertices(); ++v) {
    buf += "v ";
    for (int k = 0; k < 3; ++k) {
      if (k) buf += ' ';
      appendNumber(buf, V(v, k), options.precision);
    }
    buf += '\n';
    flush(false);
  }
  int current = -2;
  for (std::size_t f = 0; f < m; ++f) {
    if (labels && (*labels)[f] != current) {
      current = (*labels)[f];
      buf += "g ";
      buf += current >= 0 ? names[static_cast<std::size_t>(current)] : std::string(kUnlabelledGroup);
      buf += '\n';
    }
    buf += 'f';
    for (int k = 0; k < 3; ++k) {
      buf += ' ';
      appendInt(buf, static_cast<long long>(F(static_cast<Eigen::Index>(f), k)) + 1);
    }
    buf += '\n';
    flush(false);
  }
  flush(true);
}
}  // namespace detail

}  // namespace partscope
