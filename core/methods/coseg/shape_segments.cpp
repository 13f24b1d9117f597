// One shape's candidate segments (shape_segments.h): stages 1-2 of the co-segmentation on a single mesh.
#include "methods/coseg/shape_segments.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mesh/export.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/coseg/coseg.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {
// The per-object segmentation's options from a setting of segmentShape or splitSegment, checked with their names
// (`what` starts the message; a piece of `whole` is a segment of the area or a piece of the segment).
struct PerObjectSetting {
  double bandwidth, minArea;
  int maxCount, diffusionTime;
  double affinity;
};
CosegOptions checkedOptions(const PerObjectSetting& s, const std::string& what, const std::string& piece,
                            const std::string& whole) {
  if (!(s.bandwidth > 0.0 && s.bandwidth <= 1.0)) throw InvalidInput(what + ": the bandwidth must be in (0, 1]");
  if (!(s.minArea >= 0.0 && s.minArea < 1.0))
    throw InvalidInput(what + ": the smallest " + piece + " must be a fraction in [0, 1) of the " + whole);
  if (s.maxCount < 1) throw InvalidInput(what + ": at most N " + piece + "s needs N >= 1");
  if (s.diffusionTime < 0) throw InvalidInput(what + ": the diffusion time must be >= 0");
  if (!(s.affinity > 0.0 && std::isfinite(s.affinity))) throw InvalidInput(what + ": the affinity width must be > 0");
  CosegOptions o;
  o.meanShiftBandwidth = s.bandwidth;
  o.minSegmentArea = s.minArea;
  o.maxSegmentsPerShape = s.maxCount;
  o.segmentationDiffusionTime = s.diffusionTime;
  o.segmentationAffinity = s.affinity;
  return o;
}

CosegOptions segmentationOptions(const ShapeSegmentOptions& o) {
  // Checked here, with the option's name, before the descriptors take their time.
  return checkedOptions({o.bandwidth, o.minSegmentArea, o.maxSegments, o.diffusionTime, o.affinity}, "segments",
                        "segment", "area");
}

Mesh unitAreaCopy(const Mesh& mesh) {
  if (mesh.numFaces() == 0) throw InvalidInput("segments: the mesh has no faces");
  if (!(mesh.faceAreas().sum() > 0.0)) throw InvalidInput("segments: the mesh has no area (every face is degenerate)");
  NormalizeOptions no;
  no.scale = ScaleMode::UnitArea;
  return normalizeMesh(mesh, no).mesh;
}

int segmentCount(const std::vector<int>& segments) {
  return segments.empty() ? 0 : *std::max_element(segments.begin(), segments.end()) + 1;
}
}  // namespace

ShapeSegments segmentShape(const Mesh& mesh, const ShapeSegmentOptions& options, const RunControl& control) {
  const CosegOptions o = segmentationOptions(options);
  const Mesh normalized = unitAreaCopy(mesh);
  const CosegFaceDescriptors d = computeCosegFaceDescriptors(normalized, options.descriptors, control.sub(0.0, 0.8));
  control.checkpoint(80, 100, "segments: mean-shift");
  ShapeSegments out;
  out.segments = cosegPerObjectSegmentation(normalized, d.values, o);
  out.count = segmentCount(out.segments);
  out.up = d.upright.up;
  out.filledFaces = d.filledFaces;
  out.descriptors = d.values;
  control.checkpoint(100, 100, "segments");
  return out;
}

ShapeSegments resegmentShape(const Mesh& mesh, const ShapeSegments& previous, const ShapeSegmentOptions& options) {
  const CosegOptions o = segmentationOptions(options);
  ShapeSegments out = previous;
  out.segments = cosegPerObjectSegmentation(unitAreaCopy(mesh), previous.descriptors, o);
  out.count = segmentCount(out.segments);
  return out;
}

ShapeSegments splitSegment(const Mesh& mesh, const ShapeSegments& current, int segment,
                           const SegmentSplitOptions& options, const RunControl& control) {
  const CosegOptions o = checkedOptions(
      {options.bandwidth, options.minPieceArea, options.maxPieces, options.diffusionTime, options.affinity},
      "split segment", "piece", "segment");
  const int nf = mesh.numFaces();
  if (static_cast<int>(current.segments.size()) != nf || current.descriptors.rows() != nf ||
      current.descriptors.cols() != kCosegFaceDescriptors)
    throw InvalidInput("split segment: the segments or their descriptors do not fit the mesh");
  if (segment < 0 || segment >= current.count)
    throw InvalidInput("split segment: there is no segment " + std::to_string(segment) + " (the mesh has " +
                       std::to_string(current.count) + ")");
  std::vector<int> faces;
  for (int f = 0; f < nf; ++f)
    if (current.segments[static_cast<std::size_t>(f)] == segment) faces.push_back(f);
  control.checkpoint(0, 100, "split segment");
  ShapeSegments out = current;
  double segmentArea = 0.0;
  for (int f : faces) segmentArea += mesh.faceAreas()[f];
  if (faces.size() < 2 || !(segmentArea > 0.0)) return out;  // nothing to split (or only degenerate faces)
  // The segment alone, at unit area like the whole shape (the diffusion and the merge see its own geometry).
  const Mesh part = unitAreaCopy(extractFaces(mesh, faces));
  Eigen::MatrixXd d(static_cast<Eigen::Index>(faces.size()), kCosegFaceDescriptors);
  for (std::size_t i = 0; i < faces.size(); ++i)
    d.row(static_cast<Eigen::Index>(i)) = current.descriptors.row(faces[i]);
  const std::vector<int> pieces = cosegPerObjectSegmentation(part, d, o);
  control.checkpoint(90, 100, "split segment");
  const int k = segmentCount(pieces);
  if (k < 2) return out;
  std::vector<double> area(static_cast<std::size_t>(k), 0.0);
  for (std::size_t i = 0; i < faces.size(); ++i) area[static_cast<std::size_t>(pieces[i])] += part.faceAreas()[i];
  const int largest = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
  std::vector<int> id(static_cast<std::size_t>(k), -1);  // pieces are numbered by first face: new ids in that order
  id[static_cast<std::size_t>(largest)] = segment;
  int next = current.count;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    int& p = id[static_cast<std::size_t>(pieces[i])];
    if (p < 0) p = next++;
    out.segments[static_cast<std::size_t>(faces[i])] = p;
  }
  out.count = next;
  control.checkpoint(100, 100, "split segment");
  return out;
}

std::vector<std::vector<int>> similarSegments(const Mesh& mesh, const ShapeSegments& segments,
                                              const SimilarSegmentOptions& options, const RunControl& control) {
  if (!(options.maxDissimilarity >= 0.0 && std::isfinite(options.maxDissimilarity)))
    throw InvalidInput("similar segments: the threshold must be >= 0 and finite");
  if (options.bins < 1) throw InvalidInput("similar segments: at least one histogram bin is needed");
  const int nf = mesh.numFaces();
  if (static_cast<int>(segments.segments.size()) != nf || segments.descriptors.rows() != nf ||
      segments.descriptors.cols() != kCosegFaceDescriptors)
    throw InvalidInput("similar segments: the segments or their descriptors do not fit the mesh");
  std::vector<std::vector<int>> faces(static_cast<std::size_t>(std::max(0, segments.count)));
  for (int f = 0; f < nf; ++f) {
    const int s = segments.segments[static_cast<std::size_t>(f)];
    if (s < 0 || s >= segments.count)
      throw InvalidInput("similar segments: face " + std::to_string(f) + " has no segment of the " +
                         std::to_string(segments.count));
    faces[static_cast<std::size_t>(s)].push_back(f);
  }
  const int n = segments.count;
  std::vector<CosegSegmentDescriptor> desc(static_cast<std::size_t>(n));
  std::vector<char> present(static_cast<std::size_t>(n), 0);
  for (int s = 0; s < n; ++s) {
    control.checkpoint(s, n, "similar segments");
    if (faces[static_cast<std::size_t>(s)].empty()) continue;  // an id without faces is like nothing
    desc[static_cast<std::size_t>(s)] =
        computeCosegSegmentDescriptor(mesh, segments.descriptors, faces[static_cast<std::size_t>(s)], options.bins);
    present[static_cast<std::size_t>(s)] = 1;
  }
  std::vector<std::vector<int>> similar(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (present[static_cast<std::size_t>(a)] && present[static_cast<std::size_t>(b)] &&
          cosegSegmentDissimilarity(desc[static_cast<std::size_t>(a)], desc[static_cast<std::size_t>(b)]) <=
              options.maxDissimilarity) {
        similar[static_cast<std::size_t>(a)].push_back(b);
        similar[static_cast<std::size_t>(b)].push_back(a);
      }
  for (auto& v : similar) std::sort(v.begin(), v.end());
  return similar;
}

Labeling segmentLabeling(const ShapeSegments& segments) {
  Labeling l;
  for (int k = 0; k < segments.count; ++k) l.labelId("segment " + std::to_string(k + 1));
  l.faceLabels = segments.segments;
  return l;
}

FolderSegmentsReport segmentFolder(const std::filesystem::path& folder, const std::filesystem::path& out,
                                   const ShapeSegmentOptions& options, const RunControl& control) {
  segmentationOptions(options);  // bad options end the run before any mesh is read
  requireOutputOutsideFolder(folder, out, "the segments");
  const std::vector<std::filesystem::path> files = listMeshFiles(folder);
  FolderSegmentsReport report;
  bool created = false;
  const std::vector<std::string> clashes = sameStemProblems(files);
  for (std::size_t i = 0; i < files.size(); ++i) {
    control.checkpoint(i, files.size(), "segments of every shape");
    const std::string file = files[i].filename().string();
    if (!clashes[i].empty()) {
      report.skipped.emplace_back(file, clashes[i]);
      continue;
    }
    FolderSegmentsReport::Shape shape{files[i].stem().string(), out / (files[i].stem().string() + ".json")};
    Mesh mesh;
    ShapeSegments segments;
    const auto t0 = std::chrono::steady_clock::now();
    try {  // a problem of this shape skips it; one of the output (below) ends the run
      mesh = readMesh(files[i]);
      segments = segmentShape(
          mesh, options, control.sub(static_cast<double>(i) / files.size(), static_cast<double>(i + 1) / files.size()));
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      report.skipped.emplace_back(file, e.what());
      continue;
    }
    if (!created) {
      createOutputFolder(out);  // IoError naming the folder
      created = true;
    }
    writeLabels(shape.out, mesh, segmentLabeling(segments));
    shape.faces = mesh.numFaces();
    shape.segments = segments.count;
    shape.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.written.push_back(std::move(shape));
  }
  control.checkpoint(files.size(), files.size(), "segments of every shape");
  return report;
}

}  // namespace partscope
