#include "mesh/point_labels.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <utility>

#include <nanoflann.hpp>

#include "mesh/mesh_io.h"
#include "mesh/number_format.h"
#include "mesh/shape_set.h"
#include "mesh/text_scanner.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {

using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Mesh::Vertices, 3, nanoflann::metric_L2_Simple>;
using detail::appendInt;
using detail::appendNumber;

constexpr int kMaxPointLabelId = 1000000;  // as for .seg files: a name is made for each used id

// The rows of a text file of numbers: every line (blank lines and '#' comments skipped) must have as many
// values as the first.
struct Rows {
  std::vector<double> values;
  int columns = 0;
  std::size_t count() const { return columns ? values.size() / static_cast<std::size_t>(columns) : 0; }
};

Rows parseRows(std::string_view data, const std::string& fileName) {
  TextScanner s(data, fileName);
  Rows rows;
  while (s.skipSpace()) {
    int n = 0;
    while (s.moreOnLine()) {
      rows.values.push_back(s.parseDouble(s.rawToken(), "a point value"));
      ++n;
    }
    if (rows.columns == 0) rows.columns = n;
    if (n != rows.columns)
      s.fail("has " + std::to_string(n) + " values where the first line has " + std::to_string(rows.columns));
  }
  return rows;
}

int labelIdFrom(double v, const std::string& fileName, std::size_t point) {
  if (v != std::floor(v) || v < -1.0 || v > kMaxPointLabelId)
    throw IoError(fileName, "point " + std::to_string(point) + ": label " + std::to_string(v) +
                                " is not an id in [-1, " + std::to_string(kMaxPointLabelId) + "]");
  return static_cast<int>(v);
}

// File ids -> labels 0, 1, ... in increasing id order (only ids some point has), named by `named` or by the id.
void compactLabels(LabelledPoints& out, const std::vector<int>& fileIds, const std::map<int, std::string>& named) {
  std::vector<int> used;
  for (int id : fileIds)
    if (id >= 0) used.push_back(id);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (int id : used) {
    const auto it = named.find(id);
    out.names.push_back(it != named.end() ? it->second : std::to_string(id));
  }
  out.labels.resize(fileIds.size());
  for (std::size_t i = 0; i < fileIds.size(); ++i)
    out.labels[i] = fileIds[i] < 0
                        ? kUnlabelled
                        : static_cast<int>(std::lower_bound(used.begin(), used.end(), fileIds[i]) - used.begin());
}

std::vector<int> labelFileIds(std::string_view labelData, const std::string& labelFileName, std::size_t points) {
  const Rows r = parseRows(labelData, labelFileName);
  if (r.columns > 1)
    throw IoError(labelFileName,
                  "has " + std::to_string(r.columns) + " values per line: a label file has one id per point");
  if (r.count() != points)
    throw IoError(labelFileName,
                  "has " + std::to_string(r.count()) + " labels but there are " + std::to_string(points) + " points");
  std::vector<int> ids(points);
  for (std::size_t i = 0; i < points; ++i) ids[i] = labelIdFrom(r.values[i], labelFileName, i);
  return ids;
}

// "label <id> <name>" header comments (writeLabelledPoints).
std::map<int, std::string> namesFromComments(const std::vector<std::string>& comments) {
  std::map<int, std::string> names;
  for (const std::string& c : comments) {
    if (c.rfind("label ", 0) != 0) continue;
    std::size_t end = 0;
    int id = -1;
    try {
      id = std::stoi(c.substr(6), &end);
    } catch (const std::exception&) {
      continue;
    }
    const std::size_t nameStart = c.find_first_not_of(' ', 6 + end);
    if (id >= 0 && nameStart != std::string::npos && 6 + end < c.size() && c[6 + end] == ' ')
      names[id] = c.substr(nameStart);
  }
  return names;
}

// ShapeNet part's label file of a .pts: <stem>.seg in the same folder.
std::filesystem::path segBeside(const std::filesystem::path& points) {
  std::filesystem::path seg = points;
  seg.replace_extension(".seg");
  return seg;
}

void checkPoints(const LabelledPoints& points) {
  const auto n = static_cast<std::size_t>(points.numPoints());
  if (points.labels.size() != n)
    throw InvalidInput("labelled points: " + std::to_string(points.labels.size()) + " labels for " + std::to_string(n) +
                       " points");
  if (points.normals.rows() != 0 && points.normals.rows() != points.points.rows())
    throw InvalidInput("labelled points: normals do not match the points");
  for (int l : points.labels)
    if (l < kUnlabelled || l >= static_cast<int>(points.names.size()))
      throw InvalidInput("labelled points: label id " + std::to_string(l) + " out of range");
}

// A PLY point cloud (parseLabelledPoints of a buffer that starts with "ply").
LabelledPoints plyLabelledPoints(std::string_view data, const std::string& fileName, std::string_view labelData,
                                 const std::string& labelFileName) {
  std::vector<std::string> comments;
  const PolygonSoup soup = parsePlyPoints(data, fileName, &comments);
  const std::size_t n = soup.numVertices();
  if (n == 0) throw IoError(fileName, "has no points");
  if (!soup.vertexLabels.empty() && !labelData.empty())
    throw IoError(labelFileName, "gives labels for points that have theirs in " + fileName);
  if (soup.vertexLabels.empty() && labelData.empty())
    throw IoError(fileName, "has no integer vertex 'label' property: give the file of its labels, one id per point");
  std::vector<int> ids = soup.vertexLabels;
  if (ids.empty())
    ids = labelFileIds(labelData, labelFileName, n);
  else
    for (std::size_t i = 0; i < n; ++i) labelIdFrom(ids[i], fileName, i);
  LabelledPoints out;
  out.points.resize(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i)
    out.points.row(static_cast<Eigen::Index>(i)) << soup.positions[3 * i], soup.positions[3 * i + 1],
        soup.positions[3 * i + 2];
  compactLabels(out, ids, namesFromComments(comments));
  return out;
}

}  // namespace

SurfaceSamples sampleSurfaceByArea(const Mesh& mesh, int n, std::uint64_t seed) {
  std::vector<double> weights(static_cast<std::size_t>(mesh.numFaces()));
  for (int f = 0; f < mesh.numFaces(); ++f) weights[static_cast<std::size_t>(f)] = std::max(0.0, mesh.faceAreas()[f]);
  return sampleSurface(mesh, weights, n, seed);
}

SurfaceSamples sampleSurface(const Mesh& mesh, const std::vector<double>& weights, int n, std::uint64_t seed) {
  const int F = mesh.numFaces();
  if (weights.size() != static_cast<std::size_t>(F)) throw InvalidInput("sampleSurface: one weight per face needed");
  if (n < 0) throw InvalidInput("sampleSurface: negative count");
  std::vector<double> cdf(static_cast<std::size_t>(F));
  double acc = 0.0;
  for (int f = 0; f < F; ++f) {
    const double w = weights[static_cast<std::size_t>(f)];
    if (!(w >= 0.0) || !std::isfinite(w)) throw InvalidInput("sampleSurface: a weight is negative or not finite");
    cdf[static_cast<std::size_t>(f)] = (acc += w);
  }
  if (!(acc > 0.0) || !std::isfinite(acc)) throw InvalidInput("sampleSurface: the weights sum to zero");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  SurfaceSamples out;
  out.points.resize(n, 3);
  out.faces.resize(static_cast<std::size_t>(n));
  const auto& V = mesh.vertices();
  const auto& T = mesh.faces();
  for (int i = 0; i < n; ++i) {
    const double t = U(rng) * acc;
    const int f = std::min<int>(F - 1, static_cast<int>(std::upper_bound(cdf.begin(), cdf.end(), t) - cdf.begin()));
    double a = U(rng), b = U(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;  // the fold keeps the point uniform over the triangle
    const Eigen::RowVector3d p0 = V.row(T(f, 0)), p1 = V.row(T(f, 1)), p2 = V.row(T(f, 2));
    out.points.row(i) = p0 + a * (p1 - p0) + b * (p2 - p0);
    out.faces[static_cast<std::size_t>(i)] = f;
  }
  return out;
}

LabelledPoints samplePoints(const Mesh& mesh, const Labeling& labels, const PointSampleOptions& options) {
  if (!mesh.hasSurface()) throw InvalidInput("sample points: the mesh has no surface");
  validateLabeling(labels, mesh);
  if (options.count < 1 || options.count > 100000000)
    throw InvalidInput("sample points: the count " + std::to_string(options.count) + " is not in [1, 100000000]");
  std::vector<double> weights(static_cast<std::size_t>(mesh.numFaces()));
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const bool use = !options.labelledOnly || labels.faceLabels[static_cast<std::size_t>(f)] >= 0;
    weights[static_cast<std::size_t>(f)] = use ? std::max(0.0, mesh.faceAreas()[f]) : 0.0;
  }
  if (options.labelledOnly && std::all_of(weights.begin(), weights.end(), [](double w) { return w == 0.0; }))
    throw InvalidInput("sample points: no labelled face has area (labelled points only were asked for)");
  SurfaceSamples s = sampleSurface(mesh, weights, options.count, options.seed);
  LabelledPoints out;
  out.points = std::move(s.points);
  out.faces = std::move(s.faces);
  out.names = labels.names;
  out.normals.resize(options.count, 3);
  out.labels.resize(static_cast<std::size_t>(options.count));
  for (int i = 0; i < options.count; ++i) {
    const int f = out.faces[static_cast<std::size_t>(i)];
    out.normals.row(i) = mesh.faceNormals().row(f);
    out.labels[static_cast<std::size_t>(i)] = labels.faceLabels[static_cast<std::size_t>(f)];
  }
  return out;
}

Labeling faceLabelsFromPoints(const Mesh& mesh, const LabelledPoints& points, const PointTransferOptions& options,
                              PointTransferReport* report) {
  checkPoints(points);
  if (points.numPoints() == 0) throw InvalidInput("point labels: there are no points");
  if (!mesh.hasSurface()) throw InvalidInput("point labels: the mesh has no surface");
  if (options.neighbours < 1) throw InvalidInput("point labels: neighbours must be at least 1");
  if (!(options.maxSpacings > 0.0)) throw InvalidInput("point labels: the distance limit must be positive");
  const Tree tree(3, std::cref(points.points), 10);
  const int k = std::min(options.neighbours, points.numPoints());
  const double spacing = std::sqrt(mesh.totalArea() / points.numPoints());
  const double limit = options.maxSpacings * spacing;

  Labeling out;
  out.names = points.names;
  for (int i = 0; i < out.numLabels(); ++i) out.colours.push_back(defaultLabelColour(i));
  out.faceLabels.assign(static_cast<std::size_t>(mesh.numFaces()), kUnlabelled);
  std::vector<std::size_t> idx(static_cast<std::size_t>(k));
  std::vector<double> d2(static_cast<std::size_t>(k));
  std::vector<double> nearest(static_cast<std::size_t>(mesh.numFaces()));
  std::vector<std::pair<int, int>> votes;  // label, count, in order of the nearest point that has it
  PointTransferReport r;
  double farArea = 0.0;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const double q[3] = {mesh.faceCentroids()(f, 0), mesh.faceCentroids()(f, 1), mesh.faceCentroids()(f, 2)};
    nanoflann::KNNResultSet<double, std::size_t> rs(static_cast<std::size_t>(k));
    rs.init(idx.data(), d2.data());
    tree.index->findNeighbors(rs, q, nanoflann::SearchParams());
    const double d = std::sqrt(d2[0]);
    nearest[static_cast<std::size_t>(f)] = d;
    if (d > limit) {
      ++r.farFaces;
      farArea += mesh.faceAreas()[f];
      continue;
    }
    votes.clear();
    for (int j = 0; j < k; ++j) {
      const int l = points.labels[idx[static_cast<std::size_t>(j)]];
      const auto it = std::find_if(votes.begin(), votes.end(), [l](const auto& v) { return v.first == l; });
      if (it == votes.end())
        votes.emplace_back(l, 1);
      else
        ++it->second;
    }
    // The most votes; among equals the first, whose nearest point is nearest (max_element keeps the first).
    out.faceLabels[static_cast<std::size_t>(f)] =
        std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
          return a.second < b.second;
        })->first;
  }
  r.farAreaShare = farArea / mesh.totalArea();
  const auto mid = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), mid, nearest.end());
  r.medianDistance = *mid / spacing;
  if (r.farAreaShare > 0.5) {
    std::string what =
        "the points do not lie on the mesh: " + std::to_string(static_cast<int>(std::lround(100.0 * r.farAreaShare))) +
        "% of its area is more than ";
    appendNumber(what, options.maxSpacings, 3);
    what += " point spacings (";
    appendNumber(what, limit, 3);
    what += ") from every point; are the points in another frame or scale?";
    throw InvalidInput(what);
  }
  if (report) *report = r;
  return out;
}

LabelledPoints parseLabelledPoints(std::string_view data, const std::string& fileName, std::string_view labelData,
                                   const std::string& labelFileName) {
  if (data.substr(0, 3) == "ply") return plyLabelledPoints(data, fileName, labelData, labelFileName);
  const Rows rows = parseRows(data, fileName);
  const bool withLabels = rows.columns == 4 || rows.columns == 7;
  if (rows.columns != 0 && rows.columns != 3 && rows.columns != 4 && rows.columns != 6 && rows.columns != 7)
    throw IoError(fileName, "has " + std::to_string(rows.columns) +
                                " values per line: expected x y z [nx ny nz] [label] (3, 4, 6 or 7)");
  const std::size_t n = rows.count();
  if (n == 0) throw IoError(fileName, "has no points");
  if (withLabels && !labelData.empty())
    throw IoError(labelFileName, "gives labels for points that have theirs in " + fileName);
  if (!withLabels && labelData.empty())
    throw IoError(fileName,
                  "has no label column (x y z [nx ny nz] label): give the file of its labels, one id per "
                  "point (ShapeNet part: <stem>.seg beside it or in ../points_label)");
  LabelledPoints out;
  const auto c = static_cast<std::size_t>(rows.columns);
  out.points.resize(static_cast<Eigen::Index>(n), 3);
  const bool normals = rows.columns >= 6;
  if (normals) out.normals.resize(static_cast<Eigen::Index>(n), 3);
  std::vector<int> ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double* row = rows.values.data() + i * c;
    const auto ii = static_cast<Eigen::Index>(i);
    out.points.row(ii) << row[0], row[1], row[2];
    if (normals) {
      Eigen::RowVector3d nv(row[3], row[4], row[5]);
      out.normals.row(ii) = nv.norm() > 0.0 ? Eigen::RowVector3d(nv.normalized()) : nv;
    }
    if (withLabels) ids[i] = labelIdFrom(row[c - 1], fileName, i);
  }
  if (!withLabels) ids = labelFileIds(labelData, labelFileName, n);
  compactLabels(out, ids, {});
  return out;
}

Labeling readPointLabels(const std::filesystem::path& path, const std::filesystem::path& labelsPath, const Mesh& mesh,
                         const PointTransferOptions& options, PointTransferReport* report) {
  const LabelledPoints points = readLabelledPoints(path, labelsPath);
  try {
    return faceLabelsFromPoints(mesh, points, options, report);
  } catch (const InvalidInput& e) {
    throw IoError(path.string(), e.what());
  }
}

std::filesystem::path pointLabelFileFor(const std::filesystem::path& points) {
  const std::filesystem::path beside = segBeside(points);
  std::error_code ec;
  for (const std::filesystem::path& candidate :
       {beside, points.parent_path().parent_path() / "points_label" / beside.filename()})
    if (candidate != points && std::filesystem::is_regular_file(candidate, ec)) return candidate;
  return {};
}

LabelledPoints readLabelledPoints(const std::filesystem::path& path, const std::filesystem::path& givenLabels) {
  const std::filesystem::path labelsPath =
      givenLabels.empty() && lowerExtension(path) == ".pts" ? pointLabelFileFor(path) : givenLabels;
  const std::string labelText = labelsPath.empty() ? std::string() : readFileToString(labelsPath);
  if (!labelsPath.empty() && labelText.find_first_not_of(" \t\r\n") == std::string::npos)
    throw IoError(labelsPath.string(), "is empty");
  return parseLabelledPoints(readFileToString(path), path.string(), labelText, labelsPath.string());
}

std::vector<std::filesystem::path> labelledPointsFiles(const std::filesystem::path& path) {
  if (lowerExtension(path) == ".pts") return {path, segBeside(path)};
  return {path};
}

std::vector<std::filesystem::path> writeLabelledPoints(const std::filesystem::path& path,
                                                       const LabelledPoints& points) {
  checkPoints(points);
  const std::string ext = lowerExtension(path);
  const bool normals = points.normals.rows() != 0;
  const auto n = static_cast<std::size_t>(points.numPoints());
  std::string text;
  text.reserve(n * (normals ? 80 : 40) + 256);
  const auto xyz = [&](std::string& out, Eigen::Index i, bool withNormal) {
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendNumber(out, points.points(i, k), 7);
    }
    if (withNormal)
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendNumber(out, points.normals(i, k), 6);
      }
  };
  if (ext == ".pts") {  // ShapeNet part's pair: x y z here, the labels in <stem>.seg
    std::string seg;
    seg.reserve(n * 3);
    for (std::size_t i = 0; i < n; ++i) {
      xyz(text, static_cast<Eigen::Index>(i), false);
      text += '\n';
      appendInt(seg, points.labels[i]);
      seg += '\n';
    }
    const std::filesystem::path segPath = segBeside(path);
    writeTextFileAtomically(segPath, seg);
    writeTextFileAtomically(path, text);
    return {path, segPath};
  }
  if (ext == ".ply") {
    text += "ply\nformat ascii 1.0\ncomment written by PartScope\n";
    for (std::size_t l = 0; l < points.names.size(); ++l) {
      std::string name = points.names[l];
      std::replace(name.begin(), name.end(), '\n', ' ');
      text += "comment label " + std::to_string(l) + " " + name + "\n";
    }
    text += "element vertex " + std::to_string(n) + "\n";
    text += "property float x\nproperty float y\nproperty float z\n";
    if (normals) text += "property float nx\nproperty float ny\nproperty float nz\n";
    text += "property int label\nend_header\n";
  }
  for (std::size_t i = 0; i < n; ++i) {
    xyz(text, static_cast<Eigen::Index>(i), normals);
    text += ' ';
    appendInt(text, points.labels[i]);
    text += '\n';
  }
  writeTextFileAtomically(path, text);
  return {path};
}

PointFolderReport samplePointsInFolder(const std::filesystem::path& folder, const std::filesystem::path& labelsFolder,
                                       const std::filesystem::path& out, const std::string& extension,
                                       const PointSampleOptions& options, const RunControl& control) {
  if (extension != ".ply" && extension != ".txt" && extension != ".pts")
    throw InvalidInput("labelled points are written as .ply, .txt or .pts, not '" + extension + "'");
  PointFolderReport report;
  report.skipped = writeLabelledFolder(
      folder, labelsFolder, out, "the points", "sampling points",
      [&](const ShapeEntry& e) {
        report.written.push_back(
            {e.name, writeLabelledPoints(out / (e.name + extension), samplePoints(e.mesh, *e.labels, options)), {}});
      },
      control);
  return report;
}

std::filesystem::path findPointsFile(const std::filesystem::path& pointsFolder, const std::string& name) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const char* ext : {".ply", ".txt", ".pts", ".xyz"})
    if (std::filesystem::is_regular_file(pointsFolder / (name + ext), ec)) found.push_back(pointsFolder / (name + ext));
  if (std::filesystem::is_regular_file(pointsFolder / "points" / (name + ".pts"), ec))
    found.push_back(pointsFolder / "points" / (name + ".pts"));
  if (found.size() > 1)
    throw InvalidInput("two points files for " + name + ": " + found[0].string() + " and " + found[1].string() +
                       "; keep one");
  return found.empty() ? std::filesystem::path() : found[0];
}

PointFolderReport labelFolderFromPoints(const std::filesystem::path& folder, const std::filesystem::path& pointsFolder,
                                        const std::filesystem::path& out, const PointTransferOptions& options,
                                        const RunControl& control) {
  requireOutputOutsideInputs(folder, pointsFolder, out, "the labels");
  ShapeSetOptions so;
  so.loadLabels = false;
  const ShapeSet set = loadShapeSet(folder, so, control.sub(0.0, 0.5));
  const RunControl labelling = control.sub(0.5, 1.0);
  PointFolderReport report;
  bool created = false;
  for (std::size_t i = 0; i < set.shapes.size(); ++i) {
    const ShapeEntry& e = set.shapes[i];
    labelling.checkpoint(i, set.shapes.size(), "labels from points");
    if (!e.loaded) {
      report.skipped.emplace_back(e.name, e.error);
      continue;
    }
    PointFolderReport::Shape shape{e.name, {out / (e.name + ".json")}, {}};
    Labeling labels;
    try {  // a problem of this shape's points skips it; one of the output (below) ends the run
      const std::filesystem::path points = findPointsFile(pointsFolder, e.name);
      if (points.empty()) {
        report.skipped.emplace_back(
            e.name, "no points file " + e.name + ".ply, .txt, .pts or .xyz in " + pointsFolder.string());
        continue;
      }
      if (sameFile(points, e.meshPath)) {
        report.skipped.emplace_back(e.name, points.string() + " is the mesh itself");
        continue;
      }
      labels = readPointLabels(points, {}, e.mesh, options, &shape.transfer);
    } catch (const Error& err) {
      report.skipped.emplace_back(e.name, err.what());
      continue;
    }
    if (!created) {
      createOutputFolder(out);
      created = true;
    }
    writeLabels(shape.files[0], e.mesh, labels);
    report.written.push_back(std::move(shape));
  }
  return report;
}

}  // namespace partscope
