// partscope-cli info / convert / export / compare / clean-labels / rename-labels / transfer-labels / symmetry /
// mirror-labels / grow-label / consensus-labels / eval labels.
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>

#include "cli.h"
#include "eval/label_comparison.h"
#include "eval/label_consensus.h"
#include "eval/result_folder.h"
#include "eval/labeling_accuracy.h"
#include "eval/segmentation_metrics.h"
#include "geometry/label_transfer.h"
#include "geometry/mirror.h"
#include "mesh/export.h"
#include "mesh/boundary_smoothing.h"
#include "mesh/label_cleanup.h"
#include "mesh/cut_path.h"
#include "mesh/label_growth.h"
#include "mesh/part_import.h"
#include "mesh/point_labels.h"
#include "mesh/vertex_labels.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "mesh/validation.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope::cli {
namespace {
namespace fs = std::filesystem;

// Labels for a mesh: the --labels file, else labels the mesh file itself carries (PLY label
// property, OBJ groups), else a label file found by name next to the mesh, else none. A command that writes
// labels gives its output (outOption, output): a label file found by name that is the output is refused, as the
// inputs named on the command line are (rejectOutputOverInputs), so it is never replaced.
std::optional<Labeling> labelsFor(const MeshFile& file, const fs::path& meshPath,
                                  const std::optional<std::string>& labelsArg, std::string* source,
                                  const char* outOption = nullptr, const std::string& output = {}) {
  if (labelsArg) {
    *source = *labelsArg;
    return readLabels(*labelsArg, file.mesh);
  }
  if (!file.polygonLabels.empty()) {
    *source = meshPath.string() + " (embedded)";
    return labelingFromPolygons(file.mesh, file.polygonLabels, file.labelNames, meshPath.string());
  }
  if (auto found = findLabelFile(meshPath)) {
    *source = found->string();
    if (outOption) rejectOutputOverInputs(outOption, output, {*source});
    return readLabels(*found, file.mesh);
  }
  return std::nullopt;
}

// The shapes a folder command skipped or did not use, (name, why) each, as a JSON array of {"name", "why"}.
nlohmann::json namesAndReasons(const std::vector<std::pair<std::string, std::string>>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, why] : list) out.push_back({{"name", name}, {"why", why}});
  return out;
}

// MESH [LABELS] of the one-mesh edit commands (mirror-labels, grow-label, smooth-boundary, cut-label): the mesh and
// its labels as labelsFor finds them (none: nullopt), after refusing an --out that is one of the inputs.
struct MeshWithLabels {
  MeshFile file;
  std::optional<Labeling> labels;
  std::string source;  // where the labels came from
};
MeshWithLabels readMeshWithLabels(const Args& args, const fs::path& path, const std::string& out) {
  const std::optional<std::string> labelsArg =
      args.positional().size() > 1 ? std::optional<std::string>(args.positional()[1]) : std::nullopt;
  rejectOutputOverInputs("--out", out, {path.string(), labelsArg.value_or("")});
  MeshWithLabels r{readMeshFile(path), std::nullopt, {}};
  r.labels = labelsFor(r.file, path, labelsArg, &r.source, "--out", out);
  return r;
}
// The same for a command that needs the labels.
MeshWithLabels readMeshAndItsLabels(const Args& args, const fs::path& path, const std::string& out) {
  MeshWithLabels r = readMeshWithLabels(args, path, out);
  if (!r.labels) throw InvalidInput(path.string() + " has no labels: give LABELS, or put its label file beside it");
  return r;
}

// info DIR: a dataset check. Per mesh of the folder: faces, components, holes, non-manifold and
// degenerate elements, its label file (found by name) and the share of its area left unlabelled,
// or why it cannot be used; then the label vocabulary with the number of shapes that have each label.
// Pieces under this share of the area (SmallPieceOptions' default, in percent) are counted by info, so a
// dataset check shows the labelings clean-labels would change.
const double kSmallPiecePercent = 100.0 * SmallPieceOptions{}.maxAreaFraction;
int smallPieceCount(const Mesh& mesh, const Labeling& labels) {
  return static_cast<int>(findSmallPieces(mesh, labels.faceLabels, kSmallPiecePercent / 100.0).size());
}

// What a readable mesh with nothing to work on gets instead of its label column: every method skips it.
constexpr const char* kNoUsableFaces = "unusable: no faces or zero area (every method skips it)";

int runInfoFolder(const Args& args, const fs::path& dir) {
  if (args.value("labels")) throw UsageError("--labels goes with one mesh, not a folder");
  ShapeSetOptions o;
  o.badLabelsSkipShape = false;  // report the mesh and say why its labels cannot be used
  const ShapeSet set = loadShapeSet(dir, o);
  if (set.shapes.empty())
    throw InvalidInput(dir.string() + ": no meshes (.off .obj .ply .stl .gltf .glb) in this folder");
  struct Row {
    const ShapeEntry* e;
    MeshReport r;
    double unlabelledShare = 0.0;  // of the area, when labelled
    int smallPieces = 0;           // pieces under kSmallPiecePercent of the area, when labelled
    bool noSurface = false;        // readable, but no faces or zero area: every method skips it
  };
  std::vector<Row> rows;
  std::vector<int> shapesWith(set.vocabulary.size(), 0);
  int readable = 0, labelled = 0, problems = 0;
  for (const ShapeEntry& e : set.shapes) {
    Row row{&e, {}, 0.0, 0, false};
    if (e.loaded) {
      ++readable;
      row.r = computeMeshReport(e.mesh);
      row.noSurface = !e.mesh.hasSurface();
      if (e.labels) {
        ++labelled;
        const LabelStatistics st = computeLabelStatistics(e.mesh, *e.labels);
        row.unlabelledShare = row.r.totalArea > 0 ? st.unlabelledArea / row.r.totalArea : 0.0;
        row.smallPieces = smallPieceCount(e.mesh, *e.labels);
        for (std::size_t k = 0; k < st.labels.size() && k < shapesWith.size(); ++k)
          shapesWith[k] += st.labels[k].faces > 0 ? 1 : 0;
      }
    }
    problems += !e.loaded || row.noSurface || !e.labelError.empty() ? 1 : 0;
    rows.push_back(row);
  }
  if (args.flag("json")) {
    nlohmann::json j;
    j["folder"] = dir.string();
    j["meshes"] = set.shapes.size();
    j["readable"] = readable;
    j["labelled"] = labelled;
    j["shapes"] = nlohmann::json::array();
    for (const Row& row : rows) {
      const ShapeEntry& e = *row.e;
      nlohmann::json sj{{"name", e.name}, {"file", e.meshPath.string()}, {"readable", e.loaded}};
      if (!e.loaded) sj["error"] = e.error;
      if (e.loaded) {
        sj["faces"] = row.r.faces;
        sj["components"] = row.r.components;
        sj["boundary_loops"] = row.r.boundaryLoops;
        sj["non_manifold_edges"] = row.r.nonManifoldEdges;
        sj["non_manifold_vertices"] = row.r.nonManifoldVertices;
        sj["degenerate_faces"] = row.r.degenerateFaces;
        sj["duplicate_faces"] = row.r.duplicateFaces;
        if (row.noSurface) sj["error"] = kNoUsableFaces;
      }
      sj["labels_file"] = e.labelPath ? nlohmann::json(e.labelPath->string()) : nlohmann::json(nullptr);
      if (!e.labelError.empty()) sj["labels_error"] = e.labelError;
      if (e.labels) {
        sj["unlabelled_area_percent"] = 100.0 * row.unlabelledShare;
        sj["small_pieces"] = row.smallPieces;
      }
      j["shapes"].push_back(sj);
    }
    j["vocabulary"] = nlohmann::json::array();
    for (std::size_t k = 0; k < set.vocabulary.size(); ++k)
      j["vocabulary"].push_back({{"name", set.vocabulary[k]}, {"shapes", shapesWith[k]}});
    printJson(j.dump(2));
    return 0;
  }
  std::printf("%s: %zu meshes, %d readable, %d with labels\n", dir.string().c_str(), set.shapes.size(), readable,
              labelled);
  std::printf("  %-20s %9s %6s %10s %8s %6s  %s\n", "shape", "faces", "comps", "boundaries", "non-man", "degen",
              "labels (unlabelled area)");
  for (const Row& row : rows) {
    const ShapeEntry& e = *row.e;
    if (!e.loaded) {
      std::printf("  %s %s\n", padRight(e.name, 20).c_str(), e.error.c_str());
      continue;
    }
    std::string labels = "none";
    if (e.labels) {
      char share[32];
      std::snprintf(share, sizeof share, " (%.1f%%)", 100.0 * row.unlabelledShare);
      labels = e.labelPath->filename().string() + share;
      if (row.smallPieces > 0)
        labels += ", " + std::to_string(row.smallPieces) + (row.smallPieces == 1 ? " small piece" : " small pieces");
    } else if (!e.labelError.empty()) {
      labels = "unusable: " + e.labelError;
    }
    if (row.noSurface) labels = kNoUsableFaces;
    std::printf("  %s %9d %6d %10d %8d %6d  %s\n", padRight(e.name, 20).c_str(), row.r.faces, row.r.components,
                row.r.boundaryLoops, row.r.nonManifoldEdges + row.r.nonManifoldVertices, row.r.degenerateFaces,
                labels.c_str());
  }
  if (!set.vocabulary.empty()) {
    std::printf("labels (shapes that have each):\n");
    for (std::size_t k = 0; k < set.vocabulary.size(); ++k)
      std::printf("  %s %d of %d\n", padRight(set.vocabulary[k], 24).c_str(), shapesWith[k], labelled);
  }
  if (problems > 0)
    std::printf("%d shapes cannot be read, have no faces or have unusable labels (see above)\n", problems);
  int specked = 0;
  for (const Row& row : rows) specked += row.smallPieces > 0;
  if (specked > 0)
    std::printf("%d %s pieces under %g%% of the area (clean-labels DIR --out OUTDIR removes them)\n", specked,
                specked == 1 ? "labeling has" : "labelings have", kSmallPiecePercent);
  return 0;
}

int runInfo(const Args& args) {
  args.rejectUnknown({"labels", "json"});
  const fs::path path = args.positional(0, "MESH");
  std::error_code ec;
  if (fs::is_directory(path, ec)) return runInfoFolder(args, path);
  const MeshFile file = readMeshFile(path);
  const MeshReport r = computeMeshReport(file.mesh);
  std::string source;
  const auto labels = labelsFor(file, path, args.value("labels"), &source);
  if (args.flag("json")) {
    nlohmann::json j;
    j["file"] = path.string();
    j["format"] = std::string(meshFormatName(file.format));
    j["vertices"] = r.vertices;
    j["faces"] = r.faces;
    j["polygons"] = r.polygons;
    j["components"] = r.components;
    j["boundary_loops"] = r.boundaryLoops;
    j["boundary_edges"] = r.boundaryEdges;
    j["non_manifold_edges"] = r.nonManifoldEdges;
    j["non_manifold_vertices"] = r.nonManifoldVertices;
    j["degenerate_faces"] = r.degenerateFaces;
    j["duplicate_faces"] = r.duplicateFaces;
    j["unreferenced_vertices"] = r.unreferencedVertices;
    j["total_area"] = r.totalArea;
    j["bounding_diagonal"] = r.boundingDiagonal;
    if (labels) {
      const LabelStatistics st = computeLabelStatistics(file.mesh, *labels);
      j["labels_file"] = source;
      j["labels"] = nlohmann::json::array();
      for (const auto& l : st.labels)
        j["labels"].push_back({{"name", l.name}, {"faces", l.faces}, {"area", l.area}, {"pieces", l.pieces}});
      j["unlabelled_faces"] = st.unlabelledFaces;
      j["unlabelled_area"] = st.unlabelledArea;
      j["unlabelled_pieces"] = st.unlabelledPieces;
      j["small_pieces"] = smallPieceCount(file.mesh, *labels);
      j["small_piece_percent"] = kSmallPiecePercent;
    }
    printJson(j.dump(2));
    return 0;
  }
  std::printf("%s (%s)\n%s", path.string().c_str(), std::string(meshFormatName(file.format)).c_str(),
              formatMeshReport(r).c_str());
  if (labels) {
    const LabelStatistics st = computeLabelStatistics(file.mesh, *labels);
    std::printf("labels from %s:\n", source.c_str());
    std::printf("  %-24s %10s %14s %8s %7s\n", "label", "faces", "area", "area %", "pieces");
    for (const auto& l : st.labels)
      std::printf("  %s %10d %14.6g %7.2f%% %7d\n", padRight(l.name, 24).c_str(), l.faces, l.area,
                  r.totalArea > 0 ? 100.0 * l.area / r.totalArea : 0.0, l.pieces);
    std::printf("  %-24s %10d %14.6g %7.2f%% %7d\n", "(unlabelled)", st.unlabelledFaces, st.unlabelledArea,
                r.totalArea > 0 ? 100.0 * st.unlabelledArea / r.totalArea : 0.0, st.unlabelledPieces);
    const int small = smallPieceCount(file.mesh, *labels);
    if (small > 0)
      std::printf("small pieces (under %g%% of the area): %d; clean-labels gives them the label around them\n",
                  kSmallPiecePercent, small);
  } else {
    std::printf("labels: none found\n");
  }
  return 0;
}

int runConvert(const Args& args) {
  args.rejectUnknown({"labels", "labels-out", "ascii"});
  const fs::path in = args.positional(0, "IN"), out = args.positional(1, "OUT");
  const MeshFile file = readMeshFile(in);
  std::string source;
  std::optional<Labeling> labels;
  if (args.value("labels") || !file.polygonLabels.empty()) labels = labelsFor(file, in, args.value("labels"), &source);
  // Checked before anything is written: --labels-out needs labels, and may not be an input or OUT.
  if (const auto lo = args.value("labels-out")) {
    if (!labels) throw InvalidInput("--labels-out given but " + in.string() + " has no labels (pass --labels FILE)");
    std::vector<std::string> inputs{in.string()};
    if (const auto l = args.value("labels")) inputs.push_back(*l);
    rejectOutputOverInputs("--labels-out", *lo, inputs);
    if (fs::absolute(*lo).lexically_normal() == fs::absolute(out).lexically_normal())
      throw UsageError("--labels-out " + *lo + " is OUT itself; the labels would replace the converted mesh");
  }
  MeshWriteOptions w;
  w.binary = !args.flag("ascii");
  std::vector<Rgb> colours;
  if (labels) {
    w.faceLabels = &labels->faceLabels;
    w.labelNames = &labels->names;
    colours = faceColours(*labels);
    w.faceColours = &colours;
  }
  writeMesh(out, file.mesh, w);
  if (const auto lo = args.value("labels-out")) writeLabels(*lo, file.mesh, *labels);
  std::fprintf(stderr, "wrote %s (%d faces)\n", out.string().c_str(), file.mesh.numFaces());
  return 0;
}

// Said as a usage error (with the usage text) before core refuses it as bad input: --out may not be RESULTDIR,
// whose files the written ones would replace.
void rejectOutIsResultDir(const fs::path& out, const fs::path& resultDir, const char* files) {
  if (!resultDir.empty() && sameFile(out, resultDir))
    throw UsageError(std::string("--out is RESULTDIR: write the ") + files +
                     " files to another folder (the originals stay as they are)");
}

// The error of a folder command that found no labelled shape to work on.
InvalidInput noUsableLabelFiles(const fs::path& folder, const fs::path& labelsDir) {
  return InvalidInput("no mesh of " + folder.string() + " has a usable label file" +
                      (labelsDir.empty() ? std::string(" beside it") : " in " + labelsDir.string()));
}

// vertex-labels: per-vertex label files (vertex_labels.h) to a face label file, or (--to-vertices) a face
// label file to per-vertex labels; written atomically, never over an input.
int runVertexLabels(const Args& args) {
  args.rejectUnknown({"out", "to-vertices", "json"});
  const fs::path meshPath = args.positional(0, "MESH"), in = args.positional(1, "LABELS");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE is required");
  rejectOutputOverInputs("--out", *out, {meshPath.string(), in.string()});
  const Mesh mesh = readMesh(meshPath);
  const bool toVertices = args.flag("to-vertices");
  const Labeling labels = toVertices ? readLabels(in, mesh) : readVertexLabels(in, mesh);
  if (toVertices)
    writeVertexLabels(*out, mesh, labels);
  else
    writeLabels(*out, mesh, labels);
  int labelled = 0;
  for (int l : labels.faceLabels) labelled += l >= 0;
  if (args.flag("json")) {
    nlohmann::json j{{"mesh", meshPath.string()},      {"in", in.string()},        {"out", *out},
                     {"vertices", mesh.numVertices()}, {"faces", mesh.numFaces()}, {"labelled_faces", labelled},
                     {"labels", labels.names}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %d vertices, %d faces (%d labelled); wrote %s labels to %s\n", meshPath.string().c_str(),
              mesh.numVertices(), mesh.numFaces(), labelled, toVertices ? "per-vertex" : "per-face", out->c_str());
  if (toVertices && fs::path(*out).extension() != ".json")  // plain ids: say which label each id is
    for (int i = 0; i < labels.numLabels(); ++i)
      std::printf("  %d = %s\n", i, labels.names[static_cast<std::size_t>(i)].c_str());
  return 0;
}

// point-labels: labelled points (point_labels.h: a PLY with a vertex 'label', ShapeNet part's text forms) to a face
// label file, or (--to-points) a face label file to points sampled by area; for one mesh or every mesh of a folder.
// Written atomically, never over an input.
int runPointLabels(const Args& args) {
  args.rejectUnknown(
      {"out", "to-points", "count", "seed", "labelled-only", "format", "neighbours", "max-spacings", "json"});
  const bool toPoints = args.flag("to-points");
  const fs::path meshPath = args.positional(0, "MESH");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  std::error_code ec;
  const bool folder = fs::is_directory(meshPath, ec);
  PointSampleOptions sample;
  PointTransferOptions transfer;
  if (toPoints) {
    if (args.value("neighbours") || args.value("max-spacings"))
      throw UsageError("--neighbours and --max-spacings are for points to faces, not --to-points");
    sample.count = args.int32Value("count", sample.count);
    sample.seed = static_cast<std::uint64_t>(args.intValue("seed", static_cast<long long>(sample.seed)));
    sample.labelledOnly = args.flag("labelled-only");
    if (args.value("format") && !folder) throw UsageError("--format is for a folder; a file's extension says it");
  } else {
    if (args.value("count") || args.value("seed") || args.flag("labelled-only") || args.value("format"))
      throw UsageError("--count, --seed, --labelled-only and --format are for --to-points");
    transfer.neighbours = args.int32Value("neighbours", transfer.neighbours);
    transfer.maxSpacings = args.doubleValue("max-spacings", transfer.maxSpacings);
    if (transfer.neighbours < 1) throw UsageError("--neighbours K must be at least 1");
    if (!(transfer.maxSpacings > 0.0)) throw UsageError("--max-spacings S must be positive");
  }
  if (folder) {
    // point-labels DIR [RESULTDIR] --to-points --out OUTDIR | DIR POINTSDIR --out OUTDIR
    if (args.positional().size() > 2) throw UsageError("point-labels DIR takes at most one more folder");
    const fs::path second = args.positional().size() > 1 ? fs::path(args.positional()[1]) : fs::path();
    if (!toPoints && second.empty()) throw UsageError("point-labels DIR needs POINTSDIR, the folder of the points");
    if (!second.empty() && !fs::is_directory(second, ec))
      throw UsageError(second.string() + " is not a folder (point-labels DIR takes folders)");
    if (toPoints) rejectOutIsResultDir(*out, second, "point");
    const PointFolderReport r =
        toPoints ? samplePointsInFolder(
                       meshPath, second, *out,
                       choice<std::string>(args, "format", "ply", {{"ply", ".ply"}, {"txt", ".txt"}, {"pts", ".pts"}}),
                       sample)
                 : labelFolderFromPoints(meshPath, second, *out, transfer);
    for (const auto& shape : r.written) {
      std::printf("%s:", shape.name.c_str());
      for (const auto& f : shape.files) std::printf(" %s", f.string().c_str());
      if (shape.transfer.farFaces > 0)
        std::printf(" (%d faces, %.1f%% of the area, far from every point: unlabelled)", shape.transfer.farFaces,
                    100.0 * shape.transfer.farAreaShare);
      std::printf("\n");
    }
    printSkipped(r.skipped);
    if (r.written.empty()) {
      if (toPoints) throw noUsableLabelFiles(meshPath, second);
      throw InvalidInput("no mesh of " + meshPath.string() + " has usable points in " + second.string());
    }
    std::printf("%s %zu shapes into %s%s\n", toPoints ? "sampled" : "labelled", r.written.size(), out->c_str(),
                r.skipped.empty() ? "" : " (some skipped, see above)");
    return 0;
  }
  const fs::path in = args.positional(1, toPoints ? "LABELS" : "POINTS");
  if (args.positional().size() > (toPoints ? 2u : 3u))
    throw UsageError(toPoints ? "point-labels --to-points takes MESH and LABELS"
                              : "point-labels takes MESH, POINTS and at most one label file");
  const fs::path pointLabels = args.positional().size() > 2 ? fs::path(args.positional()[2]) : fs::path();
  const std::vector<fs::path> outputs = toPoints ? labelledPointsFiles(*out) : std::vector<fs::path>{*out};
  for (const fs::path& o : outputs)  // a .pts's .seg may not be an input either
    rejectOutputOverInputs("--out", o.string(), {meshPath.string(), in.string(), pointLabels.string()});
  const Mesh mesh = readMesh(meshPath);
  nlohmann::json j{{"mesh", meshPath.string()}, {"in", in.string()}, {"faces", mesh.numFaces()}};
  if (toPoints) {
    const LabelledPoints points = samplePoints(mesh, readLabels(in, mesh), sample);
    const std::vector<fs::path> files = writeLabelledPoints(*out, points);
    int labelled = 0;
    for (int l : points.labels) labelled += l >= 0;
    std::vector<std::string> written;
    for (const auto& f : files) written.push_back(f.string());
    if (args.flag("json")) {
      j.update(
          {{"out", written}, {"points", points.numPoints()}, {"labelled_points", labelled}, {"labels", points.names}});
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("%s: %d points (%d labelled) sampled by area from %d faces; wrote", meshPath.string().c_str(),
                points.numPoints(), labelled, mesh.numFaces());
    for (const auto& f : written) std::printf(" %s", f.c_str());
    std::printf("\n");
    if (lowerExtension(*out) != ".ply")  // ids only: say which label each id is
      for (int i = 0; i < static_cast<int>(points.names.size()); ++i)
        std::printf("  %d = %s\n", i, points.names[static_cast<std::size_t>(i)].c_str());
    return 0;
  }
  PointTransferReport report;
  const Labeling labels = readPointLabels(in, pointLabels, mesh, transfer, &report);
  writeLabels(*out, mesh, labels);
  int labelled = 0;
  for (int l : labels.faceLabels) labelled += l >= 0;
  if (args.flag("json")) {
    j.update({{"out", *out},
              {"labelled_faces", labelled},
              {"far_faces", report.farFaces},
              {"far_area_share", report.farAreaShare},
              {"median_distance_spacings", report.medianDistance},
              {"labels", labels.names}});
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %d faces (%d labelled) from the points of %s; wrote %s\n", meshPath.string().c_str(),
              mesh.numFaces(), labelled, in.string().c_str(), out->c_str());
  if (report.farFaces > 0)
    std::printf(
        "  %d faces (%.1f%% of the area) are more than %g point spacings from every point and stay unlabelled\n",
        report.farFaces, 100.0 * report.farAreaShare, transfer.maxSpacings);
  return 0;
}

// transfer-labels: the labels of one mesh carried to another mesh of the same object (remeshed, decimated,
// repaired: label_transfer.h), or every labelled mesh of a folder to the meshes of the same name in another.
// Written atomically, never over an input.
const char* alignmentName(TransferAlignment a) {
  return a == TransferAlignment::BoundingBox ? "bbox" : a == TransferAlignment::Rigid ? "rigid" : "none";
}

int runTransferLabels(const Args& args) {
  args.rejectUnknown({"out", "labels", "samples", "max-distance", "align", "json"});
  const fs::path sourcePath = args.positional(0, "SOURCE"), targetPath = args.positional(1, "TARGET");
  if (args.positional().size() > 2) throw UsageError("transfer-labels takes SOURCE and TARGET");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  LabelTransferOptions o;
  o.samplesPerSide = args.int32Value("samples", o.samplesPerSide);
  if (o.samplesPerSide < 1 || o.samplesPerSide > 16) throw UsageError("--samples K must be in 1..16");
  o.maxDistance = args.doubleValue("max-distance", 100.0 * o.maxDistance) / 100.0;
  if (!(o.maxDistance > 0.0 && o.maxDistance <= 1.0)) throw UsageError("--max-distance PERCENT must be in (0, 100]");
  o.alignment = choice<TransferAlignment>(args, "align", "none",
                                          {{"none", TransferAlignment::None},
                                           {"bbox", TransferAlignment::BoundingBox},
                                           {"rigid", TransferAlignment::Rigid},
                                           {"auto", TransferAlignment::Automatic}});
  std::error_code ec;
  if (fs::is_directory(sourcePath, ec)) {
    if (args.value("labels")) throw UsageError("--labels is for one mesh; a folder's labels are beside its meshes");
    if (!fs::is_directory(targetPath, ec))
      throw UsageError(targetPath.string() + " is not a folder (transfer-labels DIR takes two folders)");
    const LabelTransferFolderReport r = transferLabelsInFolder(sourcePath, targetPath, *out, o);
    for (const auto& shape : r.written) {
      std::printf("%s: %s", shape.name.c_str(), shape.out.string().c_str());
      if (shape.transfer.farFaces > 0)
        std::printf(" (%d faces, %.1f%% of the area, far from the source: unlabelled)", shape.transfer.farFaces,
                    100.0 * shape.transfer.farAreaShare);
      std::printf("\n");
    }
    printSkipped(r.skipped);
    if (r.written.empty())
      throw InvalidInput("no labelled mesh of " + sourcePath.string() + " has a mesh of its name in " +
                         targetPath.string());
    std::printf("carried the labels of %zu shapes to %s%s\n", r.written.size(), out->c_str(),
                r.skipped.empty() ? "" : " (some skipped, see above)");
    return 0;
  }
  rejectOutputOverInputs("--out", *out, {sourcePath.string(), targetPath.string(), args.valueOr("labels", "")});
  const MeshFile source = readMeshFile(sourcePath);
  std::string labelSource;
  const auto labels = labelsFor(source, sourcePath, args.value("labels"), &labelSource, "--out", *out);
  if (!labels)
    throw InvalidInput(sourcePath.string() + " has no labels: give --labels FILE, or put its label file beside it");
  const Mesh target = readMesh(targetPath);
  LabelTransferReport report;
  Labeling result;
  try {
    result = transferLabels(source.mesh, *labels, target, o, &report);
  } catch (const InvalidInput& e) {  // the meshes' problem: say which meshes, and the option that may help
    const bool apart = std::string(e.what()).find("do not overlap") != std::string::npos;
    const char* hint =
        !apart ? ""
        : o.alignment == TransferAlignment::None
            ? "; try --align bbox (another position and scale) or --align rigid (another orientation too)"
        : o.alignment == TransferAlignment::BoundingBox ? "; try --align rigid (another orientation)"
                                                        : "";
    throw InvalidInput(sourcePath.string() + " -> " + targetPath.string() + ": " + e.what() + hint);
  }
  writeLabels(*out, target, result);
  int labelled = 0;
  for (int l : result.faceLabels) labelled += l >= 0;
  if (args.flag("json")) {
    nlohmann::json j{{"source", sourcePath.string()},
                     {"labels", labelSource},
                     {"target", targetPath.string()},
                     {"out", *out},
                     {"faces", target.numFaces()},
                     {"labelled_faces", labelled},
                     {"far_faces", report.farFaces},
                     {"far_area_share", report.farAreaShare},
                     {"mixed_faces", report.mixedFaces},
                     {"alignment", alignmentName(report.alignment)},
                     {"median_distance", report.medianDistance},
                     {"largest_distance", report.largestDistance},
                     {"label_names", result.names}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %d faces (%d labelled) from the labels of %s (%s); wrote %s\n", targetPath.string().c_str(),
              target.numFaces(), labelled, sourcePath.string().c_str(), labelSource.c_str(), out->c_str());
  std::printf(
      "  %d faces lie across a boundary of the source's labels; distance to the source: median %.3g%%, "
      "largest %.3g%% of its diagonal\n",
      report.mixedFaces, 100.0 * report.medianDistance, 100.0 * report.largestDistance);
  if (report.alignment != TransferAlignment::None) std::printf("  aligned: %s\n", alignmentName(report.alignment));
  if (report.farFaces > 0)
    std::printf(
        "  %d faces (%.1f%% of the area) are farther than %g%% of the diagonal from the source and stay "
        "unlabelled\n",
        report.farFaces, 100.0 * report.farAreaShare, 100.0 * o.maxDistance);
  return 0;
}

// symmetry / mirror-labels: the plane a shape is symmetric about (geometry/mirror.h), and a labelling copied from
// one side of it to the other with left and right names swapped.
// --plane auto (default) | x | y | z (that coordinate plane through the area centroid, refined unless
// --no-refine) | NX,NY,NZ,D (exactly that plane: NX x + NY y + NZ z = D, the normal normalised).
MirrorPlaneResult mirrorPlaneFor(const Mesh& mesh, const Args& args) {
  const std::string given = args.valueOr("plane", "auto");
  MirrorPlaneOptions o;
  o.refine = !args.flag("no-refine");
  if (given == "auto" || given == "x" || given == "y" || given == "z") {
    o.start = given == "x"   ? MirrorPlaneStart::X
              : given == "y" ? MirrorPlaneStart::Y
              : given == "z" ? MirrorPlaneStart::Z
                             : MirrorPlaneStart::Automatic;
    return findMirrorPlane(mesh, o);
  }
  double v[4];
  char tail = 0;
  if (std::sscanf(given.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    throw UsageError("--plane must be auto, x, y, z or NX,NY,NZ,D (the plane NX x + NY y + NZ z = D), not " + given);
  const Eigen::Vector3d n(v[0], v[1], v[2]);
  if (!(n.norm() > 0.0) || !n.allFinite() || !std::isfinite(v[3]))
    throw UsageError("--plane NX,NY,NZ,D needs a normal that is not zero, not " + given);
  if (args.flag("no-refine"))
    throw UsageError("--no-refine is for --plane auto, x, y or z; a given plane is used as it is");
  return evaluateMirrorPlane(mesh, MirrorPlane{n.normalized(), v[3] / n.norm()});
}

nlohmann::json planeJson(const MirrorPlaneResult& r) {
  return {{"normal", {r.plane.normal.x(), r.plane.normal.y(), r.plane.normal.z()}},
          {"offset", r.plane.offset},
          {"mean_distance", r.meanDistance},
          {"matched_share", r.matchedShare}};
}

void printPlane(const MirrorPlaneResult& r) {
  std::printf(
      "plane %.6g x + %.6g y + %.6g z = %.6g; %.1f%% of the surface mirrors onto the surface (within 1%% of the "
      "diagonal), mean distance %.3g%% of the diagonal\n",
      r.plane.normal.x(), r.plane.normal.y(), r.plane.normal.z(), r.plane.offset, 100.0 * r.matchedShare,
      100.0 * r.meanDistance);
}

int runSymmetry(const Args& args) {
  args.rejectUnknown({"plane", "no-refine", "json"});
  const fs::path path = args.positional(0, "MESH");
  if (args.positional().size() > 1) throw UsageError("symmetry takes one MESH");
  const Mesh mesh = readMesh(path);
  MirrorPlaneResult r;
  try {
    r = mirrorPlaneFor(mesh, args);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path.string() + ": " + e.what());
  }
  if (args.flag("json")) {
    nlohmann::json j = planeJson(r);
    j["mesh"] = path.string();
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: ", path.string().c_str());
  printPlane(r);
  return 0;
}

int runMirrorLabels(const Args& args) {
  args.rejectUnknown({"out", "plane", "no-refine", "from", "keep-names", "max-distance", "json"});
  const fs::path path = args.positional(0, "MESH");
  if (args.positional().size() > 2) throw UsageError("mirror-labels takes MESH and LABELS");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  MirrorLabelOptions o;
  o.from = choice<MirrorSource>(
      args, "from", "auto",
      {{"auto", MirrorSource::Automatic}, {"positive", MirrorSource::Positive}, {"negative", MirrorSource::Negative}});
  o.swapSideNames = !args.flag("keep-names");
  o.maxDistance = args.doubleValue("max-distance", 100.0 * o.maxDistance) / 100.0;
  if (!(o.maxDistance > 0.0 && o.maxDistance <= 1.0)) throw UsageError("--max-distance PERCENT must be in (0, 100]");
  const MeshWithLabels input = readMeshAndItsLabels(args, path, *out);
  const MeshFile& file = input.file;
  const std::string& labelSource = input.source;
  const std::optional<Labeling>& labels = input.labels;
  MirrorPlaneResult plane;
  MirrorLabelReport report;
  Labeling result;
  try {
    plane = mirrorPlaneFor(file.mesh, args);
    o.plane = plane.plane;
    result = mirrorLabels(file.mesh, *labels, o, &report);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path.string() + ": " + e.what());
  }
  writeLabels(*out, file.mesh, result);
  if (args.flag("json")) {
    nlohmann::json swaps = nlohmann::json::array();
    for (const auto& [a, b] : report.swaps) swaps.push_back({a, b});
    nlohmann::json j{{"mesh", path.string()},
                     {"labels", labelSource},
                     {"out", *out},
                     {"plane", planeJson(plane)},
                     {"from", report.fromSide > 0 ? "positive" : "negative"},
                     {"changed_faces", report.changedFaces},
                     {"unmatched_faces", report.unmatchedFaces},
                     {"unmatched_area_share", report.unmatchedAreaShare},
                     {"swapped_names", swaps},
                     {"label_names", result.names}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: ", path.string().c_str());
  printPlane(plane);
  std::printf("  copied the %s side (labels of %s) to the other: %d faces changed; wrote %s\n",
              report.fromSide > 0 ? "positive" : "negative", labelSource.c_str(), report.changedFaces, out->c_str());
  for (const auto& [a, b] : report.swaps) std::printf("  %s -> %s on the other side\n", a.c_str(), b.c_str());
  if (report.unmatchedFaces > 0)
    std::printf(
        "  %d faces (%.1f%% of the other side's area) have no mirror image within %g%% of the diagonal and "
        "keep their labels\n",
        report.unmatchedFaces, 100.0 * report.unmatchedAreaShare, 100.0 * o.maxDistance);
  if (plane.matchedShare < 0.8)
    std::printf(
        "  the shape is far from symmetric about this plane (%.0f%% of it has a mirror image): check the "
        "result, or give --plane\n",
        100.0 * plane.matchedShare);
  return 0;
}

int runExport(const Args& args) {
  args.rejectUnknown({"out", "per-label", "per-segment", "format", "no-unlabelled"});
  const fs::path meshPath = args.positional(0, "MESH");
  const auto outDir = args.value("out");
  if (!outDir) throw UsageError("--out DIR is required");
  if (args.flag("per-label") && args.flag("per-segment"))
    throw UsageError("choose one of --per-label and --per-segment");
  ExportOptions o;
  o.mode = args.flag("per-label")     ? ExportMode::PerLabel
           : args.flag("per-segment") ? ExportMode::PerSegment
                                      : ExportMode::Whole;
  o.format = choice<MeshFormat>(args, "format", "ply",
                                {{"ply", MeshFormat::Ply},
                                 {"obj", MeshFormat::Obj},
                                 {"off", MeshFormat::Off},
                                 {"glb", MeshFormat::Glb},
                                 {"gltf", MeshFormat::Gltf}});
  o.includeUnlabelled = !args.flag("no-unlabelled");
  std::error_code ec;
  if (fs::is_directory(meshPath, ec)) {
    // export DIR [RESULTDIR]: every labelled mesh of the folder, labels beside the meshes or by name
    // from a result folder.
    if (args.positional().size() > 2) throw UsageError("export DIR takes at most one more folder (RESULTDIR)");
    const fs::path labelsDir = args.positional().size() > 1 ? fs::path(args.positional()[1]) : fs::path();
    const FolderExportReport r = exportSegmentedFolder(meshPath, labelsDir, *outDir, o);
    std::size_t files = 0;
    for (const auto& s : r.exported) {
      for (const auto& f : s.files) std::printf("%s\n", f.string().c_str());
      files += s.files.size();
    }
    printSkipped(r.skipped);
    std::printf("exported %zu shapes (%zu files) into %s%s\n", r.exported.size(), files, outDir->c_str(),
                r.skipped.empty() ? "" : " (some skipped, see above)");
    if (r.exported.empty()) throw noUsableLabelFiles(meshPath, labelsDir);
    return 0;
  }
  const fs::path labelsPath = args.positional(1, "LABELS");
  const Mesh mesh = readMesh(meshPath);
  const Labeling labels = readLabels(labelsPath, mesh);
  o.protectedFiles = {meshPath, labelsPath};
  const auto files = exportSegmentedMesh(mesh, labels, *outDir, o);
  for (const auto& f : files) std::printf("%s\n", f.string().c_str());
  return 0;
}

// A label file anyone can open that marks faces: mark(f) = 0 gives the face `good` (grey), 1 `bad` (red), -1
// leaves it unlabelled (compare --differences-out, consensus-labels --disputed-out). Written atomically.
void writeMarkedFaces(const std::string& path, const Mesh& mesh, const char* good, const char* bad,
                      const std::function<int(std::size_t)>& mark) {
  Labeling d = Labeling::unlabelled(mesh.numFaces());
  const int ids[2] = {d.labelId(good), d.labelId(bad)};
  d.colours[static_cast<std::size_t>(ids[0])] = Rgb{200, 200, 200};
  d.colours[static_cast<std::size_t>(ids[1])] = Rgb{230, 25, 75};
  for (std::size_t f = 0; f < d.faceLabels.size(); ++f)
    if (const int m = mark(f); m >= 0) d.faceLabels[f] = ids[m];
  writeLabels(path, mesh, d);
}

// A measure that can be undefined (NaN) as JSON null.
nlohmann::json numberOrNull(double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); }

// The segmentation benchmark's measures (compareSegmentations): --segments labels|pieces.
SegmentationMetricsOptions segmentationOptions(const Args& args) {
  SegmentationMetricsOptions o;
  o.unit = choice<SegmentUnit>(args, "segments", "labels",
                               {{"labels", SegmentUnit::Labels}, {"pieces", SegmentUnit::Pieces}});
  return o;
}
const char* unitName(SegmentUnit u) { return u == SegmentUnit::Labels ? "labels" : "pieces"; }

nlohmann::json segmentationJson(const SegmentationMetrics& m) {
  return {{"cut_discrepancy", numberOrNull(m.cutDiscrepancy)},
          {"cut_distance_to_reference", numberOrNull(m.cutDistanceToReference)},
          {"cut_distance_from_reference", numberOrNull(m.cutDistanceFromReference)},
          {"hamming_distance", m.hammingDistance},
          {"hamming_missing", m.hammingMissing},
          {"hamming_false_alarm", m.hammingFalseAlarm},
          {"rand_index_error", m.randIndexError},
          {"global_consistency_error", m.globalConsistencyError},
          {"local_consistency_error", m.localConsistencyError},
          {"segments", m.segments},
          {"reference_segments", m.referenceSegments}};
}

std::string measureText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", x);
  return std::isnan(x) ? std::string("undefined") : std::string(text);
}

std::string labelName(const Labeling& l, int id) {
  return id < 0 ? "(unlabelled)" : l.names[static_cast<std::size_t>(id)];
}

int runCompare(const Args& args) {
  args.rejectUnknown({"match", "json", "differences-out", "segments"});
  const fs::path meshPath = args.positional(0, "MESH"), labelsPath = args.positional(1, "LABELS"),
                 referencePath = args.positional(2, "REFERENCE");
  LabelComparisonOptions o;
  o.matching = choice<LabelMatching>(
      args, "match", "auto",
      {{"auto", LabelMatching::Auto}, {"names", LabelMatching::ByName}, {"best", LabelMatching::Best}});
  if (const auto out = args.value("differences-out"))
    rejectOutputOverInputs("--differences-out", *out, {meshPath.string(), labelsPath.string(), referencePath.string()});
  const Mesh mesh = readMesh(meshPath);
  const Labeling labels = readLabels(labelsPath, mesh), reference = readLabels(referencePath, mesh);
  const LabelComparisonResult r = compareLabelings(mesh, labels, reference, o);
  const SegmentationMetricsOptions so = segmentationOptions(args);
  const SegmentationMetrics seg = compareSegmentations(mesh, labels.faceLabels, reference.faceLabels, so);
  if (const auto out = args.value("differences-out")) {
    // Unlabelled where the reference is.
    writeMarkedFaces(*out, mesh, "agree", "differ", [&](std::size_t f) {
      return reference.faceLabels[f] < 0 ? -1 : r.differs[f] ? 1 : 0;
    });
  }
  const char* matching = r.matchingUsed == LabelMatching::ByName ? "names" : "best";
  const double total = mesh.totalArea();
  auto pct = [&](double a) { return r.comparedArea > 0.0 ? 100.0 * a / r.comparedArea : 0.0; };
  if (args.flag("json")) {
    nlohmann::json j;
    j["mesh"] = meshPath.string();
    j["labels"] = labelsPath.string();
    j["reference"] = referencePath.string();
    j["matching"] = matching;
    j["agreement"] = 100.0 * r.agreement;
    j["compared_area_fraction"] = total > 0.0 ? std::min(1.0, r.comparedArea / total) : 0.0;  // sums can round above 1
    j["faces"] = mesh.numFaces();
    j["differing_faces"] = r.differingFaces;
    j["mean_iou"] = r.meanIou;
    j["segmentation"] = segmentationJson(seg);
    j["segmentation"]["segments_from"] = unitName(so.unit);
    j["mapping"] = nlohmann::json::array();
    for (int i = 0; i < labels.numLabels(); ++i)
      j["mapping"].push_back(
          {{"label", labelName(labels, i)},
           {"reference", r.labelToReference[static_cast<std::size_t>(i)] < 0
                             ? nlohmann::json(nullptr)
                             : nlohmann::json(labelName(reference, r.labelToReference[static_cast<std::size_t>(i)]))}});
    j["parts"] = nlohmann::json::array();
    for (const auto& p : r.parts)
      j["parts"].push_back(
          {{"name", p.name}, {"area_percent", pct(p.area)}, {"agreeing_percent", pct(p.agreeing)}, {"iou", p.iou}});
    j["confusions"] = nlohmann::json::array();
    for (const auto& c : r.confusions)
      j["confusions"].push_back({{"label", labelName(labels, c.label)},
                                 {"reference", labelName(reference, c.referenceLabel)},
                                 {"area_percent", pct(c.area)}});
    printJson(j.dump(2));
    return 0;
  }
  std::printf(
      "agreement: %.2f%% of the area the reference labels (eq. 4.12, %s as the reference), labels matched by %s\n",
      100.0 * r.agreement, referencePath.string().c_str(),
      r.matchingUsed == LabelMatching::ByName ? "name" : "the best one-to-one matching");
  std::printf("faces that differ: %d of %d\n", r.differingFaces, mesh.numFaces());
  std::printf("mean IoU: %.4f over the reference's %d labels (a label neither has counts 1)\n", r.meanIou,
              reference.numLabels());
  std::printf(
      "segmentation benchmark measures (Chen et al. 2009; area-weighted; segments are %s; 0 = the same partition, "
      "lower is better):\n"
      "  cut discrepancy %s (mean distance of the cut to the reference's %s, of the reference's to it %s; in mean "
      "radii)\n"
      "  Hamming distance %.4f (missing rate %.4f, false alarm rate %.4f)\n"
      "  Rand index error %.4f, global consistency error %.4f, local consistency error %.4f\n"
      "  %d segments, the reference %d\n",
      so.unit == SegmentUnit::Labels ? "labels" : "the connected pieces of each label",
      measureText(seg.cutDiscrepancy).c_str(), measureText(seg.cutDistanceToReference).c_str(),
      measureText(seg.cutDistanceFromReference).c_str(), seg.hammingDistance, seg.hammingMissing, seg.hammingFalseAlarm,
      seg.randIndexError, seg.globalConsistencyError, seg.localConsistencyError, seg.segments, seg.referenceSegments);
  std::printf("  %-24s %-24s %8s %11s %6s\n", "reference label", "matched label", "area %", "agreeing %", "IoU");
  for (std::size_t k = 0; k < r.parts.size(); ++k) {
    std::string matched;
    for (int i = 0; i < labels.numLabels(); ++i)
      if (r.labelToReference[static_cast<std::size_t>(i)] == static_cast<int>(k))
        matched += (matched.empty() ? "" : ", ") + labelName(labels, i);
    const auto& p = r.parts[k];
    std::printf("  %s %s %7.2f%% %10.2f%% %6.3f\n", padRight(p.name, 24).c_str(),
                padRight(matched.empty() ? "-" : matched, 24).c_str(), pct(p.area), pct(p.agreeing), p.iou);
  }
  if (!r.confusions.empty()) std::printf("largest confusions (%% of the compared area):\n");
  for (std::size_t k = 0; k < r.confusions.size() && k < 5; ++k) {
    const auto& c = r.confusions[k];
    std::printf("  %s where the reference has %s: %.2f%%\n", labelName(labels, c.label).c_str(),
                labelName(reference, c.referenceLabel).c_str(), pct(c.area));
  }
  return 0;
}

// eval labels: any method's label files (one per shape, found by name) against a folder's ground
// truth, with the thesis's metric. In "set" mode the labels of every result file are one vocabulary
// (by name, as a co-segmentation's consistent cluster ids are) and ONE best matching to the truth is
// computed for the whole set (eq. 4.12 as `eval coseg` scores it); "shape" matches per shape (how
// well each shape is cut, whatever its label ids); "names" takes the names as they are.
int runEvalLabels(const Args& args) {
  args.rejectUnknown({"match", "json", "segments"});
  const fs::path resultDir = args.positional(0, "RESULTDIR"), truthDir = args.positional(1, "TRUTHDIR");
  const SegmentationMetricsOptions so = segmentationOptions(args);
  const ResultMatching mode = choice<ResultMatching>(
      args, "match", "set",
      {{"set", ResultMatching::Set}, {"shape", ResultMatching::Shape}, {"names", ResultMatching::Names}});
  std::error_code ec;
  if (!fs::is_directory(resultDir, ec)) throw IoError(resultDir.string(), "is not a folder");
  if (sameFile(resultDir, truthDir))
    throw UsageError("RESULTDIR and TRUTHDIR are the same folder: the results would be the ground truth itself");
  const ShapeSet set = loadShapeSet(truthDir);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + truthDir.string());
  if (set.vocabulary.empty()) throw InvalidInput("no ground-truth labels found in " + truthDir.string());
  const ResultFolderScores scores = scoreResultFolder(set, resultDir, mode);
  // The benchmark's measures per evaluated shape (no matching: the result's labels as segments).
  std::vector<SegmentationMetrics> seg(scores.shapes.size()), evaluatedSeg;
  for (std::size_t k = 0; k < scores.shapes.size(); ++k)
    if (scores.shapes[k].evaluated) {
      seg[k] = compareSegmentations(set.shapes[k].mesh, scores.shapes[k].result.faceLabels,
                                    set.shapes[k].labels->faceLabels, so);
      evaluatedSeg.push_back(seg[k]);
    }
  int withCut = 0;  // shapes where the cut discrepancy is defined
  const SegmentationMetrics segMean = meanSegmentationMetrics(evaluatedSeg, &withCut);
  const Labeling& vocabulary = scores.resultVocabulary;
  Labeling truthNames;  // the set's vocabulary as a labeling, for printing
  for (const auto& n : set.vocabulary) truthNames.labelId(n);
  auto truthOf = [&](int found) {
    const int t = scores.foundToTruth[static_cast<std::size_t>(found)];
    return t < 0 ? std::string() : labelName(truthNames, t);
  };
  const bool setMode = mode == ResultMatching::Set;
  if (args.flag("json")) {
    nlohmann::json j;
    j["results"] = resultDir.string();
    j["truth"] = truthDir.string();
    j["matching"] = setMode ? "set" : mode == ResultMatching::Shape ? "shape" : "names";
    j["mean"] = 100.0 * scores.mean;
    j["mean_iou"] = 100.0 * scores.meanIou;
    j["segmentation_means"] = segmentationJson(segMean);
    j["segmentation_means"]["segments_from"] = unitName(so.unit);
    j["segmentation_means"]["shapes_with_cut_discrepancy"] = withCut;
    j["evaluated"] = scores.evaluated;
    j["shapes"] = nlohmann::json::array();
    for (std::size_t k = 0; k < scores.shapes.size(); ++k) {
      const ResultShapeScore& r = scores.shapes[k];
      nlohmann::json s{{"name", r.name}, {"evaluated", r.evaluated}};
      if (r.evaluated) {
        s["accuracy"] = 100.0 * r.accuracy;
        s["iou"] = 100.0 * r.meanIou;
        s["segmentation"] = segmentationJson(seg[k]);
      }
      s["result"] = r.resultFile.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.resultFile);
      if (!r.problem.empty()) s["problem"] = r.problem;
      j["shapes"].push_back(s);
    }
    if (setMode) {
      j["mapping"] = nlohmann::json::array();
      for (int i = 0; i < vocabulary.numLabels(); ++i)
        j["mapping"].push_back({{"label", labelName(vocabulary, i)},
                                {"truth", truthOf(i).empty() ? nlohmann::json(nullptr) : nlohmann::json(truthOf(i))}});
    }
    printJson(j.dump(2));
    return 0;
  }
  std::printf("%s against the ground truth of %s (eq. 4.12, area-weighted; %s)\n", resultDir.string().c_str(),
              truthDir.string().c_str(),
              setMode                         ? "one best matching of labels for the whole set"
              : mode == ResultMatching::Shape ? "the best matching of labels per shape"
                                              : "labels matched by name");
  // The benchmark's measures: cut discrepancy, Hamming distance, Rand index error, global consistency error.
  std::printf("  %-24s %10s %7s %7s %7s %7s %7s\n", "shape", "accuracy %", "mIoU %", "CD", "HD", "RI", "GCE");
  auto row = [](const std::string& name, double accuracy, double iou, const SegmentationMetrics& m) {
    const std::string cd = std::isnan(m.cutDiscrepancy) ? "-" : measureText(m.cutDiscrepancy);
    std::printf("  %s %10.2f %7.2f %7s %7.4f %7.4f %7.4f", padRight(name, 24).c_str(), 100.0 * accuracy, 100.0 * iou,
                cd.c_str(), m.hammingDistance, m.randIndexError, m.globalConsistencyError);
  };
  for (std::size_t k = 0; k < scores.shapes.size(); ++k) {
    const ResultShapeScore& r = scores.shapes[k];
    if (r.evaluated) {
      row(r.name, r.accuracy, r.meanIou, seg[k]);
      std::printf("%s%s\n", r.problem.empty() ? "" : "  ", r.problem.c_str());
    } else {
      std::printf("  %s %10s  %s\n", padRight(r.name, 24).c_str(), "-", r.problem.c_str());
    }
  }
  row("mean", scores.mean, scores.meanIou, segMean);
  std::printf(
      "\nmean: %.2f%% over %d shapes, mean IoU %.2f%%\n"
      "CD cut discrepancy (over the %d shapes where it is defined), HD Hamming distance, RI Rand index error, GCE "
      "global consistency error: Chen et al. 2009, segments = %s, lower is better\n",
      100.0 * scores.mean, scores.evaluated, 100.0 * scores.meanIou, withCut, unitName(so.unit));
  if (setMode)
    for (int i = 0; i < vocabulary.numLabels(); ++i)
      std::printf("  %s -> %s\n", labelName(vocabulary, i).c_str(),
                  truthOf(i).empty() ? "(no truth label)" : truthOf(i).c_str());
  return 0;
}

// clean-labels: the small pieces of a labeling (specks of one label inside another part, small
// unlabelled holes) take the label of the part around them (removeSmallPieces), written atomically
// to a new label file, or for a folder to OUTDIR/<name>.json; the inputs are never replaced.
struct CleanedLabels {
  Labeling labels;
  SmallPieceResult result;
  double areaPercent = 0.0;  // of the changed faces
};

// keep: label names whose pieces stay; one the labeling lacks is an error (a typo).
CleanedLabels cleanLabels(const Mesh& mesh, const Labeling& labels, const std::string& labelsName, double percent,
                          bool fillHoles, const std::vector<std::string>& keep) {
  SmallPieceOptions o;
  o.maxAreaFraction = percent / 100.0;
  o.fillHoles = fillHoles;
  for (const std::string& name : keep) {
    const int id = labels.findLabel(name);
    if (id < 0) throw InvalidInput(labelsName + ": --keep " + name + ": no label of that name");
    o.keepLabels.push_back(id);
  }
  CleanedLabels c{labels, removeSmallPieces(mesh, labels.faceLabels, o), 0.0};
  c.labels.faceLabels = c.result.labels;
  c.areaPercent = mesh.totalArea() > 0.0 ? 100.0 * c.result.changedArea / mesh.totalArea() : 0.0;
  return c;
}

nlohmann::json cleanedJson(const SmallPieceResult& r, double areaPercent) {
  return {{"pieces_before", r.piecesBefore},     {"pieces_after", r.piecesAfter},
          {"pieces_removed", r.piecesRemoved},   {"changed_faces", r.changedFaces},
          {"changed_area_percent", areaPercent}, {"small_pieces_left", r.smallPiecesLeft}};
}

void printCleaned(const std::string& name, const SmallPieceResult& r, double areaPercent, double percent) {
  std::printf(
      "%s: %d pieces; %d smaller than %g%% of the area took the label around them (%d faces, %.3f%% of the "
      "area); %d small pieces left (kept, unlabelled with --keep-holes, or without a labelled neighbour); "
      "%d pieces now\n",
      name.c_str(), r.piecesBefore, r.piecesRemoved, percent, r.changedFaces, areaPercent, r.smallPiecesLeft,
      r.piecesAfter);
}

int runCleanLabelsFolder(const Args& args, const fs::path& shapesDir, double percent, const std::string& out) {
  const fs::path resultDir = args.positional().size() > 1 ? fs::path(args.positional(1, "RESULTDIR")) : fs::path();
  const fs::path outDir(out);
  rejectOutIsResultDir(outDir, resultDir, "cleaned");
  FolderCleanupOptions o;
  o.pieces.maxAreaFraction = percent / 100.0;
  o.pieces.fillHoles = !args.flag("keep-holes");
  o.keepNames = args.values("keep");
  const FolderCleanupReport report = cleanLabelledFolder(shapesDir, resultDir, outDir, o);
  printSkipped(report.skipped);
  if (report.cleaned.empty()) throw noUsableLabelFiles(shapesDir, resultDir);
  nlohmann::json shapes = nlohmann::json::array();
  for (const CleanedShape& c : report.cleaned) {
    if (args.flag("json")) {
      nlohmann::json j = cleanedJson(c.result, 100.0 * c.changedAreaFraction);
      j["name"] = c.name;
      j["labels"] = c.labels.string();
      j["out"] = c.out.string();
      shapes.push_back(j);
    } else {
      printCleaned(c.name, c.result, 100.0 * c.changedAreaFraction, percent);
    }
  }
  for (const std::string& name : report.unusedKeepNames)
    std::fprintf(stderr, "warning: no label file has a label '%s' (--keep)\n", name.c_str());
  if (args.flag("json")) {
    nlohmann::json j{{"folder", shapesDir.string()},
                     {"out", outDir.string()},
                     {"max_area_percent", percent},
                     {"fill_holes", !args.flag("keep-holes")},
                     {"shapes", shapes},
                     {"skipped", namesAndReasons(report.skipped)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("cleaned %zu label files into %s: %d pieces removed, %d files changed%s\n", report.cleaned.size(),
                outDir.string().c_str(), report.piecesRemoved(), report.changedShapes(),
                report.skipped.empty() ? "" : " (some skipped, see above)");
  }
  return 0;
}

int runCleanLabels(const Args& args) {
  args.rejectUnknown({"out", "max-area", "keep-holes", "keep", "json"});
  const fs::path first = args.positional(0, "MESH or DIR");
  const auto out = args.value("out");
  const double percent = args.doubleValue("max-area", 0.1);  // SmallPieceOptions' default
  if (!(percent >= 0.0 && percent < 100.0))
    throw UsageError("--max-area P is a percentage of the mesh's area in [0, 100), not " +
                     args.valueOr("max-area", ""));
  std::error_code ec;
  if (fs::is_directory(first, ec)) {
    if (!out) throw UsageError("--out OUTDIR is required (the cleaned label files go there)");
    return runCleanLabelsFolder(args, first, percent, *out);
  }
  const fs::path labelsPath = args.positional(1, "LABELS");
  if (!out) throw UsageError("--out FILE is required (the cleaned labels go there; LABELS stays as it is)");
  rejectOutputOverInputs("--out", *out, {first.string(), labelsPath.string()});
  const Mesh mesh = readMesh(first);
  const Labeling labels = readLabels(labelsPath, mesh);
  const CleanedLabels c =
      cleanLabels(mesh, labels, labelsPath.string(), percent, !args.flag("keep-holes"), args.values("keep"));
  writeLabels(*out, mesh, c.labels);
  if (args.flag("json")) {
    nlohmann::json j = cleanedJson(c.result, c.areaPercent);
    j["mesh"] = first.string();
    j["labels"] = labelsPath.string();
    j["out"] = *out;
    j["max_area_percent"] = percent;
    j["fill_holes"] = !args.flag("keep-holes");
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  printCleaned(first.string(), c.result, c.areaPercent, percent);
  std::printf("wrote %s\n", out->c_str());
  return 0;
}

// split-label: each piece of a label (at least --min-area of the surface) a label of its own, for one label file
// or every labelled shape of a folder (splitLabelIntoPieces, splitLabelInFolder).
PieceOrder pieceOrder(const Args& args) {
  const std::string o = args.valueOr("order", "area");
  if (o == "area") return PieceOrder::Area;
  if (o == "x") return PieceOrder::X;
  if (o == "y") return PieceOrder::Y;
  if (o == "z") return PieceOrder::Z;
  throw UsageError("--order must be area, x, y or z, not '" + o + "'");
}

nlohmann::json splitJson(const Labeling& labels, const LabelSplit& s) {
  nlohmann::json names = nlohmann::json::array();
  for (int id : s.newLabels) names.push_back(labels.names[static_cast<std::size_t>(id)]);
  return {{"new_labels", names}, {"small_pieces_kept", s.smallPiecesKept}};
}

int runSplitLabel(const Args& args) {
  args.rejectUnknown({"label", "out", "min-area", "order", "json"});
  const fs::path first = args.positional(0, "MESH or DIR");
  const auto out = args.value("out");
  const auto name = args.value("label");
  if (!name) throw UsageError("--label NAME is required (the label to split)");
  if (!out) throw UsageError("--out is required (FILE for one label file, OUTDIR for a folder)");
  const double percent = args.doubleValue("min-area", 0.1);  // the small-piece share
  if (!(percent >= 0.0 && percent < 100.0))
    throw UsageError("--min-area P is a percentage of the mesh's area in [0, 100), not " +
                     args.valueOr("min-area", ""));
  const PieceOrder order = pieceOrder(args);
  std::error_code ec;
  if (fs::is_directory(first, ec)) {
    const fs::path resultDir = args.positional().size() > 1 ? fs::path(args.positional(1, "RESULTDIR")) : fs::path();
    rejectOutIsResultDir(*out, resultDir, "split");
    const FolderSplitReport r = splitLabelInFolder(first, resultDir, *out, *name, percent / 100.0, order);
    printSkipped(r.skipped);
    if (r.shapes.empty()) throw noUsableLabelFiles(first, resultDir);
    int with = 0;
    nlohmann::json shapes = nlohmann::json::array();
    for (const SplitShape& s : r.shapes) {
      with += s.hasLabel;
      if (args.flag("json")) {
        nlohmann::json j{{"name", s.name}, {"out", s.out.string()}, {"has_label", s.hasLabel}};
        j["new_labels"] = static_cast<int>(s.split.newLabels.size());
        j["small_pieces_kept"] = s.split.smallPiecesKept;
        shapes.push_back(j);
      } else if (!s.hasLabel) {
        std::printf("%s: no label %s, written as it is\n", s.name.c_str(), name->c_str());
      } else {
        std::printf("%s: %s in %zu labels; %d pieces under %g%% kept the label\n", s.name.c_str(), name->c_str(),
                    s.split.newLabels.size() + 1, s.split.smallPiecesKept, percent);
      }
    }
    if (args.flag("json")) {
      std::printf("%s\n",
                  nlohmann::json{{"folder", first.string()}, {"out", *out}, {"shapes", shapes}}.dump(2).c_str());
    } else {
      std::printf("split %s in %d of %zu label files into %s%s\n", name->c_str(), with, r.shapes.size(), out->c_str(),
                  r.skipped.empty() ? "" : " (some skipped, see above)");
    }
    if (with == 0) std::fprintf(stderr, "warning: no label file has a label '%s'\n", name->c_str());
    return 0;
  }
  const fs::path labelsPath = args.positional(1, "LABELS");
  rejectOutputOverInputs("--out", *out, {first.string(), labelsPath.string()});
  const Mesh mesh = readMesh(first);
  const Labeling labels = readLabels(labelsPath, mesh);
  const int label = labels.findLabel(*name);
  if (label < 0) throw InvalidInput(labelsPath.string() + ": --label " + *name + ": no label of that name");
  const LabelSplit s = splitLabelIntoPieces(mesh, labels, label, percent / 100.0, order);
  writeLabels(*out, mesh, s.labels);
  if (args.flag("json")) {
    nlohmann::json j = splitJson(s.labels, s);
    j["mesh"] = first.string();
    j["out"] = *out;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::string names = *name;
  for (int id : s.newLabels) names += ", " + s.labels.names[static_cast<std::size_t>(id)];
  std::printf("%s: %s -> %s (%d pieces under %g%% kept %s); wrote %s\n", first.string().c_str(), name->c_str(),
              names.c_str(), s.smallPiecesKept, percent, name->c_str(), out->c_str());
  return 0;
}

// grow-label: a label grown or shrunk by a margin, or the unlabelled faces filled from their nearest labels
// (mesh/label_growth.h), for one label file.
int runGrowLabelFolder(const Args& args, const fs::path& shapesDir, const FolderGrowthOptions& o,
                       const std::string& out) {
  const fs::path resultDir = args.positional().size() > 1 ? fs::path(args.positional(1, "RESULTDIR")) : fs::path();
  rejectOutIsResultDir(out, resultDir, "edited");
  const FolderGrowthReport report = growLabelsInFolder(shapesDir, resultDir, out, o);
  printSkipped(report.skipped);
  if (report.shapes.empty()) throw noUsableLabelFiles(shapesDir, resultDir);
  int with = 0, changed = 0;
  nlohmann::json shapes = nlohmann::json::array();
  for (const GrownShape& g : report.shapes) {
    with += g.hasLabel;
    changed += g.changedFaces > 0;
    if (args.flag("json")) {
      shapes.push_back({{"name", g.name},
                        {"out", g.out.string()},
                        {"has_label", g.hasLabel},
                        {"changed_faces", g.changedFaces},
                        {"changed_area_percent", 100.0 * g.changedAreaFraction},
                        {"unlabelled_faces", g.unlabelledFaces}});
    } else if (!g.hasLabel) {
      std::printf("%s: no label %s, written as it is\n", g.name.c_str(), o.label.c_str());
    } else {
      std::printf("%s: %d faces changed (%.3f%% of the area), %d unlabelled faces left\n", g.name.c_str(),
                  g.changedFaces, 100.0 * g.changedAreaFraction, g.unlabelledFaces);
    }
  }
  if (args.flag("json")) {
    nlohmann::json j{
        {"folder", shapesDir.string()}, {"out", out}, {"shapes", shapes}, {"skipped", namesAndReasons(report.skipped)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("edited %zu label files into %s: %d changed%s\n", report.shapes.size(), out.c_str(), changed,
                report.skipped.empty() ? "" : " (some skipped, see above)");
  }
  if (o.action != GrowthAction::FillUnlabelled && with == 0)
    std::fprintf(stderr, "warning: no label file has a label '%s'\n", o.label.c_str());
  return 0;
}

int runGrowLabel(const Args& args) {
  args.rejectUnknown(
      {"out", "label", "shrink", "unlabelled-only", "fill-unlabelled", "rings", "distance", "keep", "json"});
  const fs::path path = args.positional(0, "MESH or DIR");
  if (args.positional().size() > 2) throw UsageError("grow-label takes MESH and LABELS, or DIR and RESULTDIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required (FILE for one label file, OUTDIR for a folder; the input stays)");
  const auto name = args.value("label");
  const bool fill = args.flag("fill-unlabelled");
  if (fill == name.has_value()) throw UsageError("give --label NAME (grow or --shrink it) or --fill-unlabelled");
  if (fill && (args.flag("shrink") || args.flag("unlabelled-only")))
    throw UsageError("--shrink and --unlabelled-only go with --label, not --fill-unlabelled");
  if (args.flag("shrink") && args.flag("unlabelled-only"))
    throw UsageError("--unlabelled-only is for growing, not with --shrink");
  if (args.value("rings") && args.value("distance")) throw UsageError("give --rings or --distance, not both");
  LabelGrowthOptions o;
  o.rings = args.int32Value("rings", fill ? -1 : 1);
  if (o.rings < 0 && args.value("rings")) throw UsageError("--rings N must be >= 0");
  const double percent = args.doubleValue("distance", 0.0);
  if (!(percent >= 0.0 && percent <= 100.0))
    throw UsageError("--distance PERCENT (of the bounding-box diagonal) must be in [0, 100]");
  o.unlabelledOnly = args.flag("unlabelled-only");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    FolderGrowthOptions fo;
    fo.action = fill ? GrowthAction::FillUnlabelled : args.flag("shrink") ? GrowthAction::Shrink : GrowthAction::Grow;
    fo.label = name.value_or("");
    fo.rings = o.rings;
    fo.distanceFraction = percent / 100.0;
    fo.unlabelledOnly = o.unlabelledOnly;
    fo.keepNames = args.values("keep");
    return runGrowLabelFolder(args, path, fo, *out);
  }
  const MeshWithLabels input = readMeshAndItsLabels(args, path, *out);
  const MeshFile& file = input.file;
  const std::string& labelSource = input.source;
  const std::optional<Labeling>& labels = input.labels;
  o.distance = percent / 100.0 * file.mesh.boundingDiagonal();
  if (percent > 0.0 && !(o.distance > 0.0)) throw InvalidInput(path.string() + ": a mesh without extent");
  for (const std::string& keep : args.values("keep")) {
    const int id = labels->findLabel(keep);
    if (id < 0) throw InvalidInput(labelSource + ": --keep " + keep + ": no label of that name");
    o.keepLabels.push_back(id);
  }
  int label = -1;
  if (name) {
    label = labels->findLabel(*name);
    if (label < 0) throw InvalidInput(labelSource + ": --label " + *name + ": no label of that name");
  }
  LabelGrowthResult r;
  try {
    r = fill                  ? fillUnlabelled(file.mesh, labels->faceLabels, o)
        : args.flag("shrink") ? shrinkLabel(file.mesh, labels->faceLabels, label, o)
                              : growLabel(file.mesh, labels->faceLabels, label, o);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path.string() + ": " + e.what());
  }
  Labeling result = *labels;
  result.faceLabels = r.labels;
  writeLabels(*out, file.mesh, result);
  const int unlabelled = static_cast<int>(std::count(r.labels.begin(), r.labels.end(), kUnlabelled));
  const double areaPercent = file.mesh.totalArea() > 0.0 ? 100.0 * r.changedArea / file.mesh.totalArea() : 0.0;
  const std::string action = fill ? "fill-unlabelled" : args.flag("shrink") ? "shrink" : "grow";
  char margin[64];
  if (percent > 0.0)
    std::snprintf(margin, sizeof margin, "%g%% of the diagonal", percent);
  else if (o.rings < 0)
    std::snprintf(margin, sizeof margin, "no limit");
  else
    std::snprintf(margin, sizeof margin, "%d ring%s", o.rings, o.rings == 1 ? "" : "s");
  if (args.flag("json")) {
    nlohmann::json j{{"mesh", path.string()},
                     {"labels", labelSource},
                     {"out", *out},
                     {"action", action},
                     {"label", name ? nlohmann::json(*name) : nlohmann::json()},
                     {"rings", percent > 0.0 ? nlohmann::json() : nlohmann::json(o.rings)},
                     {"distance_percent", percent > 0.0 ? nlohmann::json(percent) : nlohmann::json()},
                     {"changed_faces", r.changedFaces},
                     {"changed_area_percent", areaPercent},
                     {"unlabelled_faces", unlabelled}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  const std::string what = fill ? std::string("filled the unlabelled faces from their nearest labels")
                                : (args.flag("shrink") ? "shrank " : "grew ") + *name;
  std::printf("%s: %s (margin %s): %d faces changed (%.3f%% of the area), %d unlabelled faces left; wrote %s\n",
              path.string().c_str(), what.c_str(), margin, r.changedFaces, areaPercent, unlabelled, out->c_str());
  return 0;
}

// smooth-boundary: the boundary between two labels, or every boundary, re-optimised by a graph cut over a band
// around it (mesh/boundary_smoothing.h: the app's Edit > Smooth boundary and Smooth every boundary), for one label
// file or every labelled mesh of a folder.
int runSmoothBoundaryFolder(const Args& args, const fs::path& shapesDir, const BoundarySmoothingOptions& o,
                            const std::string& out) {
  const fs::path resultDir = args.positional().size() > 1 ? fs::path(args.positional(1, "RESULTDIR")) : fs::path();
  rejectOutIsResultDir(out, resultDir, "smoothed");
  const FolderSmoothingReport report = smoothBoundariesInFolder(shapesDir, resultDir, out, o);
  printSkipped(report.skipped);
  if (report.shapes.empty()) throw noUsableLabelFiles(shapesDir, resultDir);
  int changed = 0;
  nlohmann::json shapes = nlohmann::json::array();
  for (const SmoothedShape& sh : report.shapes) {
    changed += sh.changedFaces > 0;
    if (args.flag("json"))
      shapes.push_back({{"name", sh.name},
                        {"out", sh.out.string()},
                        {"boundaries", sh.boundaries},
                        {"changed_faces", sh.changedFaces},
                        {"changed_area_percent", 100.0 * sh.changedAreaFraction},
                        {"problem", sh.problem.empty() ? nlohmann::json() : nlohmann::json(sh.problem)}});
    else if (!sh.problem.empty())
      std::printf("%s: written as it is (%s)\n", sh.name.c_str(), sh.problem.c_str());
    else
      std::printf("%s: %d %s smoothed, %d faces changed (%.3f%% of the area)\n", sh.name.c_str(), sh.boundaries,
                  sh.boundaries == 1 ? "boundary" : "boundaries", sh.changedFaces, 100.0 * sh.changedAreaFraction);
  }
  if (args.flag("json")) {
    nlohmann::json j{
        {"folder", shapesDir.string()},       {"out", out},       {"rings", o.bandRings},
        {"convex_scale", o.convexAngleScale}, {"shapes", shapes}, {"skipped", namesAndReasons(report.skipped)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("smoothed %zu label files into %s: %d changed%s\n", report.shapes.size(), out.c_str(), changed,
                report.skipped.empty() ? "" : " (some skipped, see above)");
  }
  return 0;
}

int runSmoothBoundary(const Args& args) {
  args.rejectUnknown({"out", "label", "with", "all", "rings", "convex-scale", "json"});
  const fs::path path = args.positional(0, "MESH or DIR");
  if (args.positional().size() > 2) throw UsageError("smooth-boundary takes MESH and LABELS, or DIR and RESULTDIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required (FILE for one label file, OUTDIR for a folder; the input stays)");
  const auto name = args.value("label");
  const bool all = args.flag("all");
  if (all == name.has_value())
    throw UsageError("give --label NAME (its boundary with --with, or with its longest neighbour) or --all");
  if (all && args.value("with")) throw UsageError("--with goes with --label, not --all");
  BoundarySmoothingOptions o;
  o.bandRings = args.int32Value("rings", o.bandRings);
  if (o.bandRings < 1) throw UsageError("--rings N must be >= 1");
  o.convexAngleScale = args.doubleValue("convex-scale", o.convexAngleScale);
  if (!(o.convexAngleScale > 0.0 && o.convexAngleScale <= 1.0))
    throw UsageError("--convex-scale F must be in (0, 1] (1 = eq. 4.11 as the thesis writes it)");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    if (!all) throw UsageError("a folder takes --all (every boundary of every labelled shape)");
    return runSmoothBoundaryFolder(args, path, o, *out);
  }
  const MeshWithLabels input = readMeshAndItsLabels(args, path, *out);
  const MeshFile& file = input.file;
  const std::string& labelSource = input.source;
  const Labeling& labels = *input.labels;
  Labeling result = labels;
  nlohmann::json j{{"mesh", path.string()},
                   {"labels", labelSource},
                   {"out", *out},
                   {"rings", o.bandRings},
                   {"convex_scale", o.convexAngleScale}};
  std::string what;
  int changedFaces = 0;
  if (all) {
    AllBoundariesSmoothingResult r;
    try {
      r = smoothAllLabelBoundaries(file.mesh, labels.faceLabels, o);
    } catch (const InvalidInput& e) {
      throw InvalidInput(path.string() + ": " + e.what());
    }
    result.faceLabels = r.labels;
    changedFaces = r.changedFaces;
    j["boundaries"] = r.boundaries;
    what = "smoothed " + std::to_string(r.boundaries) + (r.boundaries == 1 ? " boundary" : " boundaries");
  } else {
    const int a = labels.findLabel(*name);
    if (a < 0) throw InvalidInput(labelSource + ": --label " + *name + ": no label of that name");
    int b = -1;
    if (const auto with = args.value("with")) {
      b = labels.findLabel(*with);
      if (b < 0) throw InvalidInput(labelSource + ": --with " + *with + ": no label of that name");
      if (b == a) throw UsageError("--with names the same label as --label");
    } else {
      b = longestBoundaryNeighbour(file.mesh, labels.faceLabels, a);
      if (b < 0) throw InvalidInput(labelSource + ": label " + *name + " touches no other label");
    }
    BoundarySmoothingResult r;
    try {
      r = smoothLabelBoundary(file.mesh, labels.faceLabels, a, b, o);
    } catch (const InvalidInput& e) {
      throw InvalidInput(path.string() + ": " + e.what());
    }
    result.faceLabels = r.labels;
    changedFaces = r.changedFaces;
    const std::string& nameB = labels.names[static_cast<std::size_t>(b)];
    j["label"] = *name;
    j["with"] = nameB;
    j["band_faces"] = r.bandFaces;
    j["energy_before"] = r.energyBefore;
    j["energy_after"] = r.energyAfter;
    what = "smoothed the boundary of " + *name + " with " + nameB + " (" + std::to_string(r.bandFaces) + " band faces)";
  }
  writeLabels(*out, file.mesh, result);
  j["changed_faces"] = changedFaces;
  if (args.flag("json")) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %s, %d rings: %d faces changed; wrote %s\n", path.string().c_str(), what.c_str(), o.bandRings,
              changedFaces, out->c_str());
  return 0;
}

// cut-label: the faces on one side of a path through given vertices take a label (mesh/cut_path.h: the app's Cut
// tool), for one label file; without labels the mesh starts unlabelled.
int runCutLabel(const Args& args) {
  args.rejectUnknown({"out", "through", "closed", "at", "label", "concavity", "json"});
  const fs::path path = args.positional(0, "MESH");
  if (args.positional().size() > 2) throw UsageError("cut-label takes MESH and, optionally, LABELS");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE is required (the input stays)");
  const auto through = args.value("through");
  if (!through) throw UsageError("--through V,V,... is required: the vertices the path runs through, in order");
  const auto name = args.value("label");
  if (!name || name->empty()) throw UsageError("--label NAME is required: the label the faces take");
  if (!args.value("at")) throw UsageError("--at FACE is required: a face on the side of the path to label");
  const int at = args.int32Value("at", -1);
  CutPathOptions co;
  co.concavity = args.doubleValue("concavity", co.concavity);
  if (!(co.concavity >= 0.0) || !std::isfinite(co.concavity)) throw UsageError("--concavity A must be >= 0");
  std::vector<int> points;
  for (long long v : args.intList("through")) {
    if (v < 0 || v > std::numeric_limits<int>::max())
      throw UsageError("--through takes vertex ids separated by commas (0-based), not " + std::to_string(v));
    points.push_back(static_cast<int>(v));
  }
  const MeshWithLabels input = readMeshWithLabels(args, path, *out);
  const MeshFile& file = input.file;
  Labeling labels = input.labels ? *input.labels : Labeling::unlabelled(file.mesh.numFaces());
  const std::string labelSource = input.labels ? input.source : "(none: the mesh starts unlabelled)";
  std::vector<int> pathVertices, faces;
  try {
    const CutGraph graph(file.mesh, co);
    pathVertices = cutPathThrough(graph, points, args.flag("closed"));
    faces = facesInsideCut(file.mesh, pathVertices, at, labels.faceLabels);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path.string() + ": " + e.what());
  }
  const int label = labels.labelId(*name);
  int changed = 0;
  double area = 0.0, length = 0.0;
  for (int f : faces)
    if (labels.faceLabels[static_cast<std::size_t>(f)] != label) {
      labels.faceLabels[static_cast<std::size_t>(f)] = label;
      ++changed;
      area += file.mesh.faceAreas()[f];
    }
  for (std::size_t i = 1; i < pathVertices.size(); ++i)
    length += (file.mesh.vertex(pathVertices[i]) - file.mesh.vertex(pathVertices[i - 1])).norm();
  writeLabels(*out, file.mesh, labels);
  const double areaPercent = file.mesh.totalArea() > 0.0 ? 100.0 * area / file.mesh.totalArea() : 0.0;
  const bool all = faces.size() == labels.faceLabels.size();
  if (args.flag("json")) {
    nlohmann::json j{{"mesh", path.string()},
                     {"labels", labelSource},
                     {"out", *out},
                     {"label", *name},
                     {"closed", args.flag("closed")},
                     {"path_vertices", pathVertices},
                     {"path_length", length},
                     {"region_faces", faces.size()},
                     {"changed_faces", changed},
                     {"changed_area_percent", areaPercent},
                     {"separates", !all}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf(
      "%s: a %s path of %zu vertices (length %.4g) through %zu points; %zu faces on the side of face %d, "
      "%d of them newly %s (%.3f%% of the area); wrote %s\n",
      path.string().c_str(), args.flag("closed") ? "closed" : "open", pathVertices.size(), length, points.size(),
      faces.size(), at, changed, name->c_str(), areaPercent, out->c_str());
  if (all)
    std::fprintf(stderr, "warning: the path does not separate face %d from any face: every face took the label\n", at);
  return 0;
}

// rename-labels: gives a result's anonymous labels (a co-segmentation's part0, part1, ...) names,
// in every label file of the result folder at once. The meshes are read to check each file fits its
// shape; each file keeps its own labels (and ids, unless two names merge); written atomically to OUT.
int runRenameLabels(const Args& args) {
  args.rejectUnknown({"map", "out"});
  const fs::path shapesDir = args.positional(0, "SHAPESDIR"), resultDir = args.positional(1, "RESULTDIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out OUTDIR is required (the renamed label files go there)");
  std::vector<std::pair<std::string, std::string>> renames;
  for (const std::string& m : args.values("map")) {
    const auto eq = m.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == m.size())
      throw UsageError("--map needs OLD=NEW (two label names), not '" + m + "'");
    renames.emplace_back(m.substr(0, eq), m.substr(eq + 1));
  }
  if (renames.empty()) throw UsageError("at least one --map OLD=NEW is required");
  const fs::path outDir(*out);
  rejectOutIsResultDir(outDir, resultDir, "renamed");
  const RenameResultFolderReport report = renameResultFolder(shapesDir, resultDir, renames, outDir);
  printSkipped(report.skipped);
  for (const RenamedResultFile& f : report.written)
    std::printf("%s -> %s\n", f.from.string().c_str(), f.to.string().c_str());
  for (const std::string& from : report.unusedNames)
    std::fprintf(stderr, "warning: no result file has a label '%s'\n", from.c_str());
  const int written = static_cast<int>(report.written.size()), problems = static_cast<int>(report.skipped.size());
  std::printf("renamed the labels of %d result files into %s%s\n", written, outDir.string().c_str(),
              problems > 0 ? " (some skipped, see above)" : "");
  if (written == 0)
    throw InvalidInput("no result file of " + resultDir.string() + " fits a mesh of " + shapesDir.string());
  return 0;
}

// import-partnet: a PartNet shape folder (part_import.h: result_after_merging.json or result.json over objs/*.obj)
// to one labelled mesh, or every shape folder of a PartNet data folder to a labelled folder. Written atomically.
int runImportPartNet(const Args& args) {
  args.rejectUnknown({"out", "level", "instances", "no-weld", "hierarchy", "labels-out", "category", "format", "json"});
  const fs::path in = args.positional(0, "DIR");
  if (args.positional().size() > 1) throw UsageError("import-partnet takes one folder");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  PartNetOptions o;
  o.level = args.int32Value("level", o.level);
  if (o.level < 0) throw UsageError("--level must be 0 (the finest parts) or more");
  o.merge.weld = !args.flag("no-weld");
  o.instances = args.flag("instances");
  std::error_code ec;
  if (!fs::is_directory(in, ec)) throw IoError(in.string(), "is not a folder");
  if (isPartNetShapeFolder(in) || args.value("hierarchy")) {
    if (args.value("category") || args.value("format"))
      throw UsageError(
          "--category and --format are for a folder of PartNet shapes; --out's extension gives the "
          "format of one shape");
    o.hierarchy = args.valueOr("hierarchy", "");
    const fs::path labelsOut =
        args.value("labels-out") ? fs::path(*args.value("labels-out")) : importedLabelsPath(*out);
    const PartNetShape shape = importPartNetShapeAs(in, *out, labelsOut, o);  // never over what it reads
    const Mesh& m = shape.parts.mesh;
    if (args.flag("json")) {
      nlohmann::json j{{"folder", in.string()},
                       {"hierarchy", shape.hierarchyFile.string()},
                       {"category", shape.category},
                       {"mesh", *out},
                       {"labels_file", labelsOut.string()},
                       {"vertices", m.numVertices()},
                       {"faces", m.numFaces()},
                       {"pieces", shape.parts.firstFace.size()},
                       {"welded_vertices", shape.parts.weldedVertices},
                       {"labels", shape.parts.labels.names},
                       {"unused_objs", shape.unusedObjs}};
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("%s (%s): %zu pieces, %d vertices (%d welded), %d faces, %d labels at level %d; wrote %s and %s\n",
                in.string().c_str(), shape.category.empty() ? "no category" : shape.category.c_str(),
                shape.parts.firstFace.size(), m.numVertices(), shape.parts.weldedVertices, m.numFaces(),
                shape.parts.labels.numLabels(), o.level, out->c_str(), labelsOut.string().c_str());
    for (const std::string& n : shape.parts.labels.names) std::printf("  %s\n", n.c_str());
    if (!shape.unusedObjs.empty())
      std::printf("  (%zu piece%s in objs/ that no part lists left out, e.g. %s)\n", shape.unusedObjs.size(),
                  shape.unusedObjs.size() == 1 ? "" : "s", shape.unusedObjs.front().c_str());
    return 0;
  }
  if (args.value("labels-out"))
    throw UsageError("--labels-out is for one shape; a folder's labels go beside the meshes");
  const std::string extension =
      choice<std::string>(args, "format", "ply", {{"ply", ".ply"}, {"off", ".off"}, {"obj", ".obj"}, {"glb", ".glb"}});
  const PartNetFolderReport r = importPartNetFolder(in, *out, extension, args.valueOr("category", ""), o);
  for (const auto& s : r.written)
    std::printf("%s: %d faces, %zu labels; wrote %s\n", s.name.c_str(), s.faces, s.labelNames.size(),
                s.mesh.string().c_str());
  printSkipped(r.skipped);
  if (r.otherCategory > 0) std::printf("%d shapes of other categories left out\n", r.otherCategory);
  if (r.written.empty())
    throw InvalidInput("no PartNet shape of " + in.string() +
                       (args.value("category") ? " in category " + *args.value("category") : std::string()) +
                       " could be imported");
  std::printf("imported %zu shapes into %s%s\n", r.written.size(), out->c_str(),
              r.skipped.empty() ? "" : " (some skipped, see above)");
  return 0;
}

// consensus-labels: the per-face majority of several labelings of one mesh, or of the label files of several
// folders for the meshes of one (eval/label_consensus.h), with their agreement.
LabelConsensusOptions consensusOptions(const Args& args) {
  LabelConsensusOptions o;
  o.matching = choice<LabelMatching>(
      args, "match", "auto",
      {{"auto", LabelMatching::Auto}, {"names", LabelMatching::ByName}, {"best", LabelMatching::Best}});
  o.minVotes = args.int32Value("min-votes", 0);
  if (o.minVotes < 0 || (args.value("min-votes") && o.minVotes == 0))
    throw UsageError("--min-votes K must be >= 1 (without it: a strict majority)");
  o.fillDisputed = args.flag("fill-disputed");
  return o;
}

const char* matchingName(LabelMatching m) { return m == LabelMatching::ByName ? "names" : "best"; }
std::string kappaText(double kappa) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", kappa);
  return std::isnan(kappa) ? std::string("undefined (one category)") : std::string(text);
}

int runConsensusFolder(const Args& args, const fs::path& shapesDir, const std::string& out) {
  if (args.value("disputed-out")) throw UsageError("--disputed-out goes with one mesh, not a folder");
  std::vector<fs::path> sources;
  for (std::size_t k = 1; k < args.positional().size(); ++k) sources.emplace_back(args.positional()[k]);
  if (sources.size() < 2) throw UsageError("consensus-labels DIR takes two or more folders of label files");
  for (const fs::path& s : sources) rejectOutIsResultDir(out, s, "consensus");
  const FolderConsensusReport r = consensusOfFolders(shapesDir, sources, out, consensusOptions(args));
  printSkipped(r.skipped);
  for (const auto& [name, why] : r.problems) std::fprintf(stderr, "%s: not used: %s\n", name.c_str(), why.c_str());
  if (args.flag("json")) {
    nlohmann::json j{{"folder", shapesDir.string()},
                     {"out", out},
                     {"matching", matchingName(r.matchingUsed)},
                     {"labels", r.names},
                     {"kappa", numberOrNull(r.kappa)}};
    j["sources"] = nlohmann::json::array();
    for (std::size_t s = 0; s < sources.size(); ++s)
      j["sources"].push_back({{"folder", sources[s].string()}, {"agreement", 100.0 * r.sourceAgreement[s]}});
    j["shapes"] = nlohmann::json::array();
    for (const ConsensusShapeReport& sh : r.shapes) {
      nlohmann::json agreement = nlohmann::json::array();
      for (double a : sh.sourceAgreement) agreement.push_back(a < 0.0 ? nlohmann::json() : nlohmann::json(100.0 * a));
      j["shapes"].push_back({{"name", sh.name},
                             {"out", sh.out.string()},
                             {"labelings", sh.sources},
                             {"disputed_area_percent", 100.0 * sh.disputedArea},
                             {"unanimous_area_percent", 100.0 * sh.unanimousArea},
                             {"kappa", numberOrNull(sh.kappa)},
                             {"agreement", agreement}});
    }
    j["skipped"] = namesAndReasons(r.skipped);
    j["not_used"] = namesAndReasons(r.problems);
    printJson(j.dump(2));
    return 0;
  }
  for (const ConsensusShapeReport& sh : r.shapes)
    std::printf("%s: %d labelings, %.2f%% of the area unanimous, %.2f%% disputed, kappa %s\n", sh.name.c_str(),
                sh.sources, 100.0 * sh.unanimousArea, 100.0 * sh.disputedArea, kappaText(sh.kappa).c_str());
  std::printf("agreement with the consensus (eq. 4.12, mean over the shapes each labels):\n");
  for (std::size_t s = 0; s < sources.size(); ++s)
    std::printf("  %s: %.2f%%\n", sources[s].string().c_str(), 100.0 * r.sourceAgreement[s]);
  std::printf("wrote %zu label files to %s (labels matched by %s; Fleiss' kappa over the set %s)\n", r.shapes.size(),
              out.c_str(), r.matchingUsed == LabelMatching::ByName ? "name" : "overlap", kappaText(r.kappa).c_str());
  return 0;
}

int runConsensusLabels(const Args& args) {
  args.rejectUnknown({"out", "match", "min-votes", "fill-disputed", "disputed-out", "json"});
  const fs::path first = args.positional(0, "MESH or DIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required (FILE for one mesh, OUTDIR for a folder; the inputs stay)");
  std::error_code ec;
  if (fs::is_directory(first, ec)) return runConsensusFolder(args, first, *out);
  std::vector<std::string> files(args.positional().begin() + 1, args.positional().end());
  if (files.size() < 2) throw UsageError("consensus-labels MESH takes two or more label files");
  std::vector<std::string> inputs = files;
  inputs.push_back(first.string());
  rejectOutputOverInputs("--out", *out, inputs);
  const auto disputedOut = args.value("disputed-out");
  if (disputedOut) {
    rejectOutputOverInputs("--disputed-out", *disputedOut, inputs);
    if (sameFile(*disputedOut, *out)) throw UsageError("--disputed-out and --out are the same file");
  }
  const LabelConsensusOptions o = consensusOptions(args);
  const Mesh mesh = readMesh(first);
  std::vector<Labeling> labelings;
  for (const std::string& f : files) labelings.push_back(readLabels(f, mesh));
  ConsensusInput in{&mesh, {}};
  for (const Labeling& l : labelings) in.labelings.push_back(&l);
  const LabelConsensusResult r = computeLabelConsensus({in}, o);
  const ConsensusShape& sh = r.shapes[0];
  writeLabels(*out, mesh, sh.labels);
  if (disputedOut) {
    // Unlabelled where the vote leaves a face unlabelled.
    writeMarkedFaces(*disputedOut, mesh, "agreed", "disputed", [&](std::size_t f) {
      return sh.disputed[f] ? 1 : sh.labels.faceLabels[f] >= 0 ? 0 : -1;
    });
  }
  const int unlabelled =
      static_cast<int>(std::count(sh.labels.faceLabels.begin(), sh.labels.faceLabels.end(), kUnlabelled));
  if (args.flag("json")) {
    nlohmann::json j{{"mesh", first.string()},
                     {"out", *out},
                     {"matching", matchingName(r.matchingUsed)},
                     {"labels", r.names},
                     {"disputed_faces", sh.disputedFaces},
                     {"filled_faces", sh.filledFaces},
                     {"unlabelled_faces", unlabelled},
                     {"disputed_area_percent", 100.0 * sh.disputedArea},
                     {"unanimous_area_percent", 100.0 * sh.unanimousArea},
                     {"kappa", numberOrNull(sh.kappa)}};
    j["sources"] = nlohmann::json::array();
    for (std::size_t s = 0; s < files.size(); ++s) {
      nlohmann::json map = nlohmann::json::object();
      for (std::size_t k = 0; k < r.sourceLabels[s].size(); ++k) {
        const int c = r.sourceToConsensus[s][k];
        map[r.sourceLabels[s][k]] = c < 0 ? nlohmann::json() : nlohmann::json(r.names[static_cast<std::size_t>(c)]);
      }
      j["sources"].push_back({{"file", files[s]}, {"agreement", 100.0 * sh.sourceAgreement[s]}, {"labels", map}});
    }
    printJson(j.dump(2));
    return 0;
  }
  std::printf(
      "%s: %zu labelings, labels matched by %s; %.2f%% of the area unanimous, %.2f%% disputed (%d faces%s); "
      "Fleiss' kappa %s\n",
      first.string().c_str(), files.size(), r.matchingUsed == LabelMatching::ByName ? "name" : "overlap",
      100.0 * sh.unanimousArea, 100.0 * sh.disputedArea, sh.disputedFaces,
      o.fillDisputed ? (", " + std::to_string(sh.filledFaces) + " filled").c_str() : "", kappaText(sh.kappa).c_str());
  std::printf("agreement with the consensus (eq. 4.12):\n");
  for (std::size_t s = 0; s < files.size(); ++s)
    std::printf("  %s: %.2f%%\n", files[s].c_str(), 100.0 * sh.sourceAgreement[s]);
  std::printf("wrote %s (%d unlabelled faces)\n", out->c_str(), unlabelled);
  return 0;
}

}  // namespace

PARTSCOPE_CLI_COMMAND("clean-labels",
                      "clean-labels MESH LABELS --out FILE | DIR [RESULTDIR] --out OUTDIR [--max-area PERCENT] "
                      "[--keep-holes] [--keep LABEL ...] [--json]",
                      "Remove small pieces of a labeling: pieces under PERCENT of the area (default 0.1) take the "
                      "label they share the longest boundary with; small unlabelled holes fill unless --keep-holes; "
                      "--keep leaves a label's pieces as they are.",
                      {"keep-holes", "json"}, runCleanLabels);
PARTSCOPE_CLI_COMMAND("split-label",
                      "split-label MESH LABELS --label NAME --out FILE | DIR [RESULTDIR] --label NAME --out OUTDIR "
                      "[--min-area PERCENT] [--order area|x|y|z] [--json]",
                      "Give each piece of a label (faces joined by edges, at least PERCENT of the area, default 0.1) "
                      "a label of its own: the first in the order (largest, or lowest along an axis) keeps the "
                      "name, the others become \"NAME 2\", \"NAME 3\", ...",
                      {"json"}, runSplitLabel);
PARTSCOPE_CLI_COMMAND("rename-labels",
                      "rename-labels SHAPESDIR RESULTDIR --map OLD=NEW [--map OLD=NEW ...] --out OUTDIR",
                      "Name a result's labels (e.g. a co-segmentation's part0, part1) in every label file at once; "
                      "labels given one name merge.",
                      {}, runRenameLabels);
PARTSCOPE_CLI_COMMAND("info", "info MESH [--labels FILE] [--json] | info DIR [--json]",
                      "Validation report and label statistics (faces and area per label); for a folder, one line "
                      "per mesh and the labels' vocabulary (a dataset check).",
                      {"json"}, runInfo);
PARTSCOPE_CLI_COMMAND(
    "convert", "convert IN OUT [--labels FILE] [--labels-out FILE] [--ascii]",
    "Convert between OFF/OBJ/PLY/STL/glTF (.gltf, .glb) keeping face order; labels travel as PLY 'label' / "
    "OBJ groups / glTF materials (one primitive per label, named and coloured).",
    {"ascii"}, runConvert);
PARTSCOPE_CLI_COMMAND("vertex-labels", "vertex-labels MESH LABELS --out FILE [--to-vertices] [--json]",
                      "Per-vertex labels (one id per vertex per line, -1 unlabelled; PartScope JSON with "
                      "\"vertex_labels\"; {\"name\": [vertex ids], ...}; a PLY with a vertex 'label') to a face label "
                      "file: a face takes the "
                      "label of most of its corners. "
                      "--to-vertices: a face label file to per-vertex labels (each vertex the label with the most "
                      "area around it).",
                      {"to-vertices", "json"}, runVertexLabels);
PARTSCOPE_CLI_COMMAND(
    "point-labels",
    "point-labels MESH POINTS [POINT_LABELS] --out LABELS [--neighbours K] [--max-spacings S] [--json] "
    "| MESH LABELS --to-points --out POINTS [--count N] [--seed N] [--labelled-only] [--json] "
    "| DIR POINTSDIR --out OUTDIR [...] | DIR [RESULTDIR] --to-points --out OUTDIR [--format ply|txt|pts] "
    "[...]",
    "Labelled points (a PLY with a vertex 'label'; text lines x y z [nx ny nz] label; ShapeNet part's "
    ".pts with its .seg as POINT_LABELS) to a face label file: each face the label most of the K "
    "points nearest its centroid have (default 5); faces farther than S point spacings (default 4) "
    "from every point stay unlabelled. --to-points: N points (default 2048) sampled by area, each "
    "with its face's label and normal, to .ply (names kept), .txt (x y z nx ny nz label) or .pts "
    "(+ .seg). For a folder: every mesh from its points found by name in POINTSDIR (NAME.ply, .txt, "
    ".pts, .xyz or points/NAME.pts), or every labelled mesh to OUTDIR/NAME.ply (--format).",
    {"to-points", "labelled-only", "json"}, runPointLabels);
PARTSCOPE_CLI_COMMAND(
    "transfer-labels",
    "transfer-labels SOURCE TARGET --out LABELS [--labels FILE] [--samples K] [--max-distance PERCENT] "
    "[--align none|bbox|rigid|auto] [--json] | SOURCEDIR TARGETDIR --out OUTDIR [...]",
    "Carry the labels of a mesh to another mesh of the same object (remeshed, decimated, subdivided, "
    "repaired): each target face is cut into K x K triangles (default 3) whose centres take the label of the "
    "closest point of the source, and the face the label with the most area; faces farther than PERCENT of "
    "the diagonal (default 2) stay unlabelled. --align bbox matches the bounding boxes first (a copy "
    "normalised to a unit box); --align rigid also finds a rotation (principal axes, then ICP); --align auto "
    "tries them in turn, as the app does. For folders: every "
    "labelled mesh to the mesh of its name, OUTDIR/NAME.json.",
    {"json"}, runTransferLabels);
PARTSCOPE_CLI_COMMAND("symmetry", "symmetry MESH [--plane auto|x|y|z|NX,NY,NZ,D] [--no-refine] [--json]",
                      "The plane the shape is mirror-symmetric about (the coordinate and principal planes through "
                      "the centroid, refined by a reflective ICP; x|y|z: from that coordinate plane; NX,NY,NZ,D: "
                      "the plane NX x + NY y + NZ z = D as it is) and how much of the surface has a mirror image.",
                      {"no-refine", "json"}, runSymmetry);
PARTSCOPE_CLI_COMMAND(
    "mirror-labels",
    "mirror-labels MESH [LABELS] --out FILE [--plane auto|x|y|z|NX,NY,NZ,D] [--no-refine] "
    "[--from auto|positive|negative] [--keep-names] [--max-distance PERCENT] [--json]",
    "Copy the labels of one side of the plane of symmetry (as `symmetry` finds it) to the other: each face of "
    "the other side takes the label of the face its mirror image lands on, with left and right swapped in the "
    "names (left_arm -> right_arm, arm.L -> arm.R) unless --keep-names. --from auto copies the side with more "
    "labelled area. Faces whose mirror image is farther than PERCENT of the diagonal (default 2) from the "
    "surface, or lands on an unlabelled face, keep their labels. LABELS: else in the file, else found by name.",
    {"no-refine", "keep-names", "json"}, runMirrorLabels);
PARTSCOPE_CLI_COMMAND(
    "grow-label",
    "grow-label MESH [LABELS] --out FILE (--label NAME [--shrink] [--unlabelled-only] | --fill-unlabelled) "
    "[--rings N | --distance PERCENT] [--keep NAME ...] [--json] | DIR [RESULTDIR] --out OUTDIR [...]",
    "Grow a label by a margin (the faces within N rings of its boundary, default 1, or within PERCENT of the "
    "diagonal of it, take it; --unlabelled-only: only unlabelled faces), or --shrink it (its faces within the "
    "margin take the label of the nearest face outside it), or --fill-unlabelled: every unlabelled face the "
    "labels reach (within the margin when given) takes the nearest label. Labels of --keep never change and stop "
    "the growth. LABELS: else in the file, else found by name. For a folder: every labelled mesh (labels beside it, or "
    "by "
    "name from RESULTDIR) to OUTDIR/NAME.json; a shape without the label is written as it is; a distance is a share "
    "of each mesh's diagonal.",
    {"shrink", "unlabelled-only", "fill-unlabelled", "json"}, runGrowLabel);
PARTSCOPE_CLI_COMMAND(
    "smooth-boundary",
    "smooth-boundary MESH [LABELS] --out FILE (--label NAME [--with NAME] | --all) [--rings N] [--convex-scale F] "
    "[--json] | DIR [RESULTDIR] --all --out OUTDIR [...]",
    "Smooth the boundary between two labels, as the app's Edit > Smooth boundary does: the faces of either label "
    "within "
    "N rings of their boundary (default 3) are relabelled by a graph cut whose cut cost is eq. 4.11's -log(theta / "
    "pi) x length, with a convex edge's angle counted at F (default 0.1: the boundary settles on the concave crease "
    "between the parts, not on a part's own rim), and a small cost for each face changed. --with: the other label "
    "(default: the one sharing the longest boundary with --label). --all: every boundary in turn, the longest first "
    "(Smooth every boundary). LABELS: else in the file, else found by name. For a folder: every labelled mesh (labels "
    "beside it, or by name from RESULTDIR) to OUTDIR/NAME.json.",
    {"all", "json"}, runSmoothBoundary);
PARTSCOPE_CLI_COMMAND(
    "cut-label",
    "cut-label MESH [LABELS] --out FILE --through V,V,... [--closed] --at FACE --label NAME [--concavity A] [--json]",
    "Cut along a path, as the app's Cut tool does: the path runs along the edges through the given vertices "
    "(0-based, in order; --closed adds the way back to the first), each leg the cheapest where an edge costs its "
    "length, less on concave creases (--concavity, default 2; 0: the shortest path). The faces reached from face "
    "FACE without crossing the path, through faces of FACE's label only, take the label NAME (added when new). "
    "LABELS: else in the file, else found by name, else the mesh starts unlabelled.",
    {"closed", "json"}, runCutLabel);
PARTSCOPE_CLI_COMMAND(
    "consensus-labels",
    "consensus-labels MESH LABELS LABELS [LABELS ...] --out FILE [--match auto|names|best] [--min-votes K] "
    "[--fill-disputed] [--disputed-out FILE] [--json] | DIR SOURCEDIR SOURCEDIR [SOURCEDIR ...] --out OUTDIR [...]",
    "The consensus of several labelings of one mesh (annotators, methods, runs): each face takes the label most "
    "of them give, when at least K do (default: a strict majority); a face where none does is disputed and "
    "stays unlabelled, or with --fill-disputed takes the nearest agreed label along the surface. Labels are "
    "matched by name, or by overlap with the first labeling (--match best; auto: by name unless the names are "
    "placeholders such as 0, 1 or part0, or another labeling's are mostly other names). Prints each labeling's "
    "agreement with the consensus (eq. "
    "4.12) and Fleiss' kappa. For a folder: each mesh's label files found by name in every SOURCEDIR (DIR itself "
    "for the files beside the meshes), matched over the whole set, to OUTDIR/NAME.json.",
    {"fill-disputed", "json"}, runConsensusLabels);
PARTSCOPE_CLI_COMMAND(
    "import-partnet",
    "import-partnet SHAPEDIR --out MESH [--labels-out FILE] [--level N] [--instances] [--no-weld] [--hierarchy "
    "FILE] [--json] | DATADIR --out OUTDIR [--category NAME] [--format ply|off|obj|glb] [--level N] [--instances] "
    "[--no-weld]",
    "A PartNet shape folder (its part tree result_after_merging.json, else result.json, over the pieces "
    "in objs/) as one mesh with a label per part: the names below the root down to depth N (default 1; "
    "0 = every leaf's whole path), joined by '/'; --instances gives each part at that depth a label of its "
    "own (NAME, NAME 2, ...). Pieces are welded where they touch unless --no-weld. "
    "The labels go to MESH's stem .json unless --labels-out. For a folder of shape folders: OUTDIR/<id>.ply "
    "with OUTDIR/<id>.json each (--category keeps one meta.json model_cat).",
    {"instances", "no-weld", "json"}, runImportPartNet);
PARTSCOPE_CLI_COMMAND(
    "export",
    "export MESH LABELS | DIR [RESULTDIR] --out OUTDIR [--per-label|--per-segment] [--format "
    "ply|obj|off|glb|gltf] [--no-unlabelled]",
    "Export a segmented mesh, or every labelled mesh of a folder (labels beside the meshes or by name "
    "from RESULTDIR): colour-per-label PLY / OBJ groups / glTF with one named, coloured part per label "
    "(Blender, three.js, model viewers), or one file per label or segment.",
    {"per-label", "per-segment", "no-unlabelled"}, runExport);
PARTSCOPE_CLI_COMMAND("compare",
                      "compare MESH LABELS REFERENCE [--match auto|names|best] [--segments labels|pieces] "
                      "[--differences-out FILE] [--json]",
                      "Compare two labelings of one mesh: agreement (eq. 4.12), per-part and mean IoU, confusions, "
                      "and the segmentation benchmark's measures (cut discrepancy, Hamming, Rand index, GCE/LCE).",
                      {"json"}, runCompare);
PARTSCOPE_CLI_COMMAND(
    "eval labels", "eval labels RESULTDIR TRUTHDIR [--match set|shape|names] [--segments labels|pieces] [--json]",
    "Score any method's label files against a folder's ground truth (eq. 4.12, one matching per set; mean IoU; "
    "the segmentation benchmark's measures).",
    {"json"}, runEvalLabels);

}  // namespace partscope::cli
