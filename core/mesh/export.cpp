#include "mesh/export.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "mesh/shape_set.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {
namespace fs = std::filesystem;

Mesh extractFaces(const Mesh& mesh, const std::vector<int>& faces, std::string name, std::vector<int>* vertexMap) {
  std::vector<int> remap(static_cast<std::size_t>(mesh.numVertices()), -1);
  Mesh::Faces F(static_cast<Eigen::Index>(faces.size()), 3);
  int next = 0;
  std::vector<int> used;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces()(faces[i], k);
      if (remap[v] < 0) {
        remap[v] = next++;
        used.push_back(v);
      }
      F(static_cast<Eigen::Index>(i), k) = remap[v];
    }
  Mesh::Vertices V(next, 3);
  for (int i = 0; i < next; ++i) V.row(i) = mesh.vertices().row(used[static_cast<std::size_t>(i)]);
  if (vertexMap) *vertexMap = remap;
  return Mesh(std::move(V), std::move(F), {}, std::move(name));
}

std::vector<int> labelSegments(const Mesh& mesh, const std::vector<int>& faceLabels, int* numSegments) {
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<int> seg(static_cast<std::size_t>(mesh.numFaces()), -1);
  std::vector<int> stack;
  int next = 0;
  for (int s = 0; s < mesh.numFaces(); ++s) {
    if (seg[s] >= 0) continue;
    seg[s] = next;
    stack.push_back(s);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
        const int g = adj.neighbours[e];
        if (seg[g] < 0 && faceLabels[g] == faceLabels[s]) {
          seg[g] = next;
          stack.push_back(g);
        }
      }
    }
    ++next;
  }
  if (numSegments) *numSegments = next;
  return seg;
}

std::vector<std::map<int, double>> segmentBorders(const Mesh& mesh, const std::vector<int>& segments, int numSegments) {
  const int F = mesh.numFaces();
  if (static_cast<int>(segments.size()) != F) throw InvalidInput("segmentBorders: one id per face required");
  for (int s : segments)
    if (s < 0 || s >= numSegments) throw InvalidInput("segmentBorders: segment id out of range");
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<std::map<int, double>> border(numSegments);  // neighbour segment -> shared boundary length
  for (int u = 0; u < F; ++u)
    for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
      const int a = segments[u], b = segments[adj.neighbours[k]];
      if (a != b) border[a][b] += adj.edgeLength[k];  // the edge is seen from b's side too, for border[b][a]
    }
  return border;
}

namespace {
// ASCII letters, digits, '-', '_' and '.' stay, and so do the bytes of multi-byte UTF-8 characters
// (a mesh "é46" or a part "pièce" keeps its name); every other character (path separators, spaces,
// shell and Windows-reserved characters, control bytes) becomes '_'.
std::string safeName(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (!(u >= 0x80 || std::isalnum(u) || c == '-' || c == '_' || c == '.')) c = '_';
  }
  return s.empty() ? std::string("label") : s;
}
}  // namespace

std::vector<fs::path> exportSegmentedMesh(const Mesh& mesh, const Labeling& labels, const fs::path& outDir,
                                          const ExportOptions& options) {
  validateLabeling(labels, mesh);
  const std::string base = safeName(mesh.name().empty() ? std::string("mesh") : mesh.name());
  const std::string ext = "." + std::string(meshFormatName(options.format));
  auto labelName = [&](int l) {
    return l < 0 ? std::string("unlabelled") : safeName(labels.names[static_cast<std::size_t>(l)]);
  };
  // The files to write (Whole: one, with no face list), planned before anything is written.
  struct Planned {
    fs::path path;
    std::string name;
    std::vector<int> faces;
  };
  std::vector<Planned> plan;
  if (options.mode == ExportMode::Whole) {
    plan.push_back({outDir / (base + ext), base, {}});
  } else {
    std::vector<int> group;  // per face: label (PerLabel) or segment (PerSegment)
    int groups = 0;
    if (options.mode == ExportMode::PerLabel) {
      group = labels.faceLabels;
      groups = labels.numLabels();
    } else {
      group = labelSegments(mesh, labels.faceLabels, &groups);
    }
    // Bucket faces by group; unlabelled PerLabel faces go to bucket "groups".
    std::vector<std::vector<int>> buckets(static_cast<std::size_t>(groups) + 1);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int g = group[static_cast<std::size_t>(f)];
      buckets[g < 0 ? static_cast<std::size_t>(groups) : static_cast<std::size_t>(g)].push_back(f);
    }
    // Two labels can map to one file name ("leg 1" and "leg/1", or a part named "unlabelled"): the
    // later one gets a suffix, so no file of this export overwrites another.
    std::set<std::string> used;
    for (std::size_t g = 0; g < buckets.size(); ++g) {
      if (buckets[g].empty()) continue;
      const int label = labels.faceLabels[static_cast<std::size_t>(buckets[g].front())];
      if (label < 0 && !options.includeUnlabelled) continue;
      const std::string stem = options.mode == ExportMode::PerLabel
                                   ? base + "_" + labelName(label)
                                   : base + "_seg" + std::to_string(g) + "_" + labelName(label);
      std::string name = stem;
      for (int k = 2; !used.insert(name).second; ++k) name = stem + "_" + std::to_string(k);
      plan.push_back({outDir / (name + ext), name, std::move(buckets[g])});
    }
  }
  for (const Planned& p : plan)
    for (const fs::path& keep : options.protectedFiles)
      if (sameFile(p.path, keep))
        throw InvalidInput("export: " + p.path.string() +
                           " is the file being exported from; choose another output folder or format");
  createOutputFolder(outDir);
  std::vector<fs::path> written;
  MeshWriteOptions w;
  w.format = options.format;
  if (options.mode == ExportMode::Whole) {
    const std::vector<Rgb> colours = faceColours(labels);
    w.faceLabels = &labels.faceLabels;
    w.labelNames = &labels.names;
    w.faceColours = &colours;
    writeMesh(plan.front().path, mesh, w);
    written.push_back(plan.front().path);
    return written;
  }
  for (const Planned& p : plan) {
    writeMesh(p.path, extractFaces(mesh, p.faces, p.name), w);
    written.push_back(p.path);
  }
  return written;
}

FolderExportReport exportSegmentedFolder(const fs::path& shapesDir, const fs::path& labelsDir, const fs::path& outDir,
                                         const ExportOptions& options, const RunControl& control) {
  requireOutputOutsideInputs(shapesDir, labelsDir, outDir, "export");
  const LabelledShapes in = loadLabelledShapes(shapesDir, labelsDir, control.sub(0.0, 0.5));
  FolderExportReport report;
  report.skipped = in.unusable;
  const RunControl writing = control.sub(0.5, 1.0);
  for (std::size_t i = 0; i < in.set.shapes.size(); ++i) {
    const ShapeEntry& e = in.set.shapes[i];
    writing.checkpoint(i, in.set.shapes.size(), "exporting");
    ExportOptions o = options;
    o.protectedFiles.push_back(e.meshPath);
    o.protectedFiles.push_back(*e.labelPath);
    try {
      report.exported.push_back({e.name, exportSegmentedMesh(e.mesh, *e.labels, outDir, o)});
    } catch (const InvalidInput& ex) {
      report.skipped.emplace_back(e.name, ex.what());
    }
  }
  return report;
}

}  // namespace partscope
