#include "mesh/vertex_labels.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "mesh/mesh_io.h"
#include "mesh/text_scanner.h"
#include "util/json_number.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {

// True when label a with share sa beats label b with share sb: the larger share; on a tie (relative
// 1e-9, so the rounding of an equilateral face does not decide) the smaller id, a label before kUnlabelled.
bool wins(int a, double sa, int b, double sb, double scale) {
  const double tolerance = 1e-9 * scale;
  if (sa > sb + tolerance) return true;
  if (sb > sa + tolerance) return false;
  if ((a == kUnlabelled) != (b == kUnlabelled)) return b == kUnlabelled;
  return a < b;
}

// The mixed Voronoi areas of the three corners of a triangle (Meyer et al. 2003).
std::array<double, 3> cornerShares(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const std::array<Eigen::Vector3d, 3> p{p0, p1, p2};
  const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
  std::array<double, 3> shares{0.0, 0.0, 0.0};
  if (!(area > 0.0)) return shares;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
    if (a.dot(b) < 0.0) {  // obtuse at corner i
      for (int k = 0; k < 3; ++k) shares[k] = k == i ? 0.5 * area : 0.25 * area;
      return shares;
    }
  }
  // cot of the angle at corner k = dot / |cross| of its two edges, |cross| = 2 * area.
  const auto cotAt = [&](int k) { return (p[(k + 1) % 3] - p[k]).dot(p[(k + 2) % 3] - p[k]) / (2.0 * area); };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    shares[i] = ((p[i] - p[j]).squaredNorm() * cotAt(k) + (p[i] - p[k]).squaredNorm() * cotAt(j)) / 8.0;
  }
  return shares;
}

// Labels named by their ids ("0", "1", ...), as for .seg, with the faces' labels from the vertices'. Ids over
// a million are refused as .seg's are (a name is made for every id up to the largest).
Labeling labelingFromVertexIds(const std::vector<int>& values, const Mesh& mesh, const std::string& fileName) {
  Labeling out;
  const int maxId = values.empty() ? -1 : *std::max_element(values.begin(), values.end());
  if (maxId > 1000000) throw IoError(fileName, "label id " + std::to_string(maxId) + " is implausibly large");
  for (int i = 0; i <= maxId; ++i) {
    out.names.push_back(std::to_string(i));
    out.colours.push_back(defaultLabelColour(i));
  }
  out.faceLabels = faceLabelsFromVertexLabels(mesh, values);
  return out;
}

// A JSON object: a PartScope label file (it has "format"), or label names with their vertex ids.
Labeling parseVertexGroups(std::string_view data, const std::string& fileName, const Mesh& mesh) {
  nlohmann::ordered_json j;  // the labels in the file's order
  try {
    j = nlohmann::ordered_json::parse(data.begin(), data.end());
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fileName, std::string("invalid JSON: ") + e.what());
  }
  if (j.contains("format")) return labelingFromJson(nlohmann::json(j), fileName, mesh);
  const auto n = static_cast<std::size_t>(mesh.numVertices());
  std::vector<int> vertexLabels(n, kUnlabelled);
  Labeling out;
  for (const auto& [name, ids] : j.items()) {
    if (!ids.is_array())
      throw IoError(fileName, "neither a PartScope label file nor label names with lists of vertex ids: \"" + name +
                                  "\" is not a list");
    const int label = out.numLabels();
    out.names.push_back(name);
    out.colours.push_back(defaultLabelColour(label));
    for (const auto& id : ids) {
      int v = -1;
      if (!jsonToInt(id, v) || v < 0 || static_cast<std::size_t>(v) >= n)
        throw IoError(fileName, "\"" + name + "\" lists vertex " + jsonShown(id) + " (the mesh has " +
                                    std::to_string(n) + " vertices, numbered from 0)");
      int& slot = vertexLabels[static_cast<std::size_t>(v)];
      if (slot != kUnlabelled && slot != label)
        throw IoError(fileName, "vertex " + std::to_string(v) + " is listed under \"" +
                                    out.names[static_cast<std::size_t>(slot)] + "\" and \"" + name + "\"");
      slot = label;
    }
  }
  out.faceLabels = faceLabelsFromVertexLabels(mesh, vertexLabels);
  return out;
}

}  // namespace

std::vector<int> faceLabelsFromVertexLabels(const Mesh& mesh, const std::vector<int>& vertexLabels) {
  if (vertexLabels.size() != static_cast<std::size_t>(mesh.numVertices()))
    throw InvalidInput("faceLabelsFromVertexLabels: " + std::to_string(vertexLabels.size()) +
                       " vertex labels for a mesh of " + std::to_string(mesh.numVertices()) + " vertices");
  for (int l : vertexLabels)
    if (l < kUnlabelled) throw InvalidInput("faceLabelsFromVertexLabels: label id " + std::to_string(l));
  std::vector<int> out(static_cast<std::size_t>(mesh.numFaces()));
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto v = [&](int k) { return mesh.faces()(f, k); };
    const int l0 = vertexLabels[v(0)], l1 = vertexLabels[v(1)], l2 = vertexLabels[v(2)];
    if (l0 == l1 || l0 == l2) {
      out[f] = l0;
    } else if (l1 == l2) {
      out[f] = l1;
    } else {
      const std::array<double, 3> s =
          cornerShares(mesh.vertices().row(v(0)).transpose(), mesh.vertices().row(v(1)).transpose(),
                       mesh.vertices().row(v(2)).transpose());
      const std::array<int, 3> l{l0, l1, l2};
      const double scale = s[0] + s[1] + s[2];
      int best = 0;
      for (int k = 1; k < 3; ++k)
        if (wins(l[k], s[k], l[best], s[best], scale)) best = k;
      out[f] = l[best];
    }
  }
  return out;
}

std::vector<int> vertexLabelsFromFaceLabels(const Mesh& mesh, const std::vector<int>& faceLabels) {
  if (faceLabels.size() != static_cast<std::size_t>(mesh.numFaces()))
    throw InvalidInput("vertexLabelsFromFaceLabels: " + std::to_string(faceLabels.size()) +
                       " face labels for a mesh of " + std::to_string(mesh.numFaces()) + " faces");
  // The faces around each vertex, as offsets into one array.
  const auto n = static_cast<std::size_t>(mesh.numVertices());
  std::vector<int> offsets(n + 1, 0);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) ++offsets[static_cast<std::size_t>(mesh.faces()(f, k)) + 1];
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  std::vector<int> faces(static_cast<std::size_t>(offsets[n])), next(offsets.begin(), offsets.end() - 1);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) faces[static_cast<std::size_t>(next[mesh.faces()(f, k)]++)] = f;
  std::vector<int> out(n, kUnlabelled);
  std::vector<std::pair<int, double>> around;  // label, area
  for (std::size_t v = 0; v < n; ++v) {
    around.clear();
    double total = 0.0;
    for (int k = offsets[v]; k < offsets[v + 1]; ++k) {
      const int f = faces[static_cast<std::size_t>(k)];
      const int l = faceLabels[static_cast<std::size_t>(f)];
      if (l < kUnlabelled) throw InvalidInput("vertexLabelsFromFaceLabels: label id " + std::to_string(l));
      const double a = mesh.faceAreas()(f);
      total += a;
      auto it = std::find_if(around.begin(), around.end(), [l](const auto& e) { return e.first == l; });
      if (it == around.end())
        around.emplace_back(l, a);
      else
        it->second += a;
    }
    if (around.empty()) continue;
    std::size_t best = 0;
    for (std::size_t k = 1; k < around.size(); ++k)
      if (wins(around[k].first, around[k].second, around[best].first, around[best].second, total)) best = k;
    out[v] = around[best].first;
  }
  return out;
}

Labeling readVertexLabels(const std::filesystem::path& path, const Mesh& mesh) {
  const std::string ext = lowerExtension(path);
  if (ext == ".ply") {
    const MeshFile file = readMeshFile(path);
    if (file.mesh.numVertices() != mesh.numVertices())
      throw IoError(path.string(), "has " + std::to_string(file.mesh.numVertices()) + " vertices but the mesh has " +
                                       std::to_string(mesh.numVertices()));
    if (file.vertexLabels.empty()) throw IoError(path.string(), "has no per-vertex integer 'label' property");
    return labelingFromVertexIds(file.vertexLabels, mesh, path.string());
  }
  return parseVertexLabels(readFileToString(path), path.string(), mesh);
}

Labeling parseVertexLabels(std::string_view data, const std::string& fileName, const Mesh& mesh) {
  const auto start = data.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && data[start] == '{') return parseVertexGroups(data, fileName, mesh);
  TextScanner s(data, fileName);
  std::vector<int> values;
  values.reserve(static_cast<std::size_t>(mesh.numVertices()));
  while (s.skipSpace()) {
    if (values.size() >= static_cast<std::size_t>(mesh.numVertices()))
      s.fail("more labels than the mesh has vertices (" + std::to_string(mesh.numVertices()) + ")");
    const std::int64_t v = s.parseInt(s.rawToken(), "label id");
    if (v < -1 || v > 1000000) s.fail("label id " + std::to_string(v) + " out of range");
    values.push_back(static_cast<int>(v));
  }
  if (values.size() != static_cast<std::size_t>(mesh.numVertices()))
    throw IoError(fileName, "has " + std::to_string(values.size()) + " labels but the mesh has " +
                                std::to_string(mesh.numVertices()) + " vertices");
  return labelingFromVertexIds(values, mesh, fileName);
}

void writeVertexLabels(const std::filesystem::path& path, const Mesh& mesh, const Labeling& labels) {
  validateLabeling(labels, mesh);
  const std::vector<int> v = vertexLabelsFromFaceLabels(mesh, labels.faceLabels);
  const std::string ext = lowerExtension(path);
  if (ext == ".json") {
    writeTextFileAtomically(path, vertexLabelsToJson(labels, mesh, v));
    return;
  }
  if (ext == ".ply") {  // the mesh with a per-vertex 'label' property
    MeshWriteOptions o;
    o.format = MeshFormat::Ply;
    o.vertexLabels = &v;
    writeMesh(path, mesh, o);
    return;
  }
  std::string text;
  text.reserve(v.size() * 3);
  for (int l : v) text += std::to_string(l) + '\n';
  writeTextFileAtomically(path, text);
}

}  // namespace partscope
