#pragma once
// Writing a co-segmentation to a folder, shared by `partscope-cli coseg` and the GUI's
// Tools > Co-segment dataset: per used shape <name>.seg and <name>.json (refined labels, named
// part0..part{L-1}), <name>_initial.seg when the refinement ran, and report.json (options,
// per-stage timing, sigma, eigenvalues, cluster sizes, per-shape status). Every file is written
// atomically (temporary file, then rename); report.json is written last, so a folder with a
// report.json holds a complete result. A shape whose files cannot be written is reported in
// report.json ("labels not written: ...") and the others are still written.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/labeling_accuracy.h"
#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "mesh/shape_set.h"
#include "methods/coseg/coseg.h"

namespace partscope {

// A loaded folder as co-segmentation input (failed meshes reported, not fatal), and the meshes
// to write its result with (nullptr where a mesh failed to load), in the set's order.
// examples = true: shapes with labels become guided-mode examples (their ids are the set vocabulary's,
// so load the set with remapToVocabulary); the set must outlive the inputs.
std::vector<CosegInputShape> cosegInputs(const ShapeSet& set, bool examples = false);
std::vector<const Mesh*> cosegMeshes(const ShapeSet& set);
// Guided mode on a set loaded with its labels: L = the size of the examples' vocabulary when
// options.numLabels is 0, more labels are named part<k>, and options.labelNames is set. Throws
// InvalidInput when no shape of the set is labelled or numLabels is below the vocabulary's size
// (the message names `folder`).
void setGuidedLabels(CosegOptions& options, const ShapeSet& set, const std::filesystem::path& folder);

// A co-segmentation scored against the ground truth of its set: thesis eq. 4.12, area-weighted,
// with ONE best matching of clusters to ground-truth labels for the whole set (Hungarian), for the
// initial and the refined labeling. What `partscope-cli eval coseg` reports and the app's
// Co-segment dataset shows when the folder has label files.
struct CosegEvaluation {
  SetAccuracyResult initial, refined;  // over the evaluated shapes, in `evaluated` order
  std::vector<std::size_t> evaluated;  // indices into result.shapes: used shapes that have ground truth
  std::vector<double> segmentOracle;   // per evaluated shape: the accuracy if every candidate segment took its
                                       // area-majority ground-truth label (the upper bound of the initial labeling)
  double segmentOracleMean = 0.0;
  // Per evaluated shape: the mean part IoU under the same set matching (meanPartIou over the set's vocabulary, as
  // eval labels gives it), and their means.
  std::vector<double> initialIou, refinedIou;
  double initialIouMean = 0.0, refinedIouMean = 0.0;
};
// The segment oracle of one shape: area of the faces whose segment's area-majority ground-truth
// label is their own, over the labelled area (0 without labelled area).
double segmentOracleAccuracy(const Mesh& mesh, const std::vector<int>& segments, const std::vector<int>& truth);
// result.shapes[k] is the co-segmentation of set.shapes[idx[k]]. Pre: the set was loaded with its
// labels remapped to its vocabulary (the default). Shapes without ground truth are left out; with
// none at all, the means are 0 and `evaluated` is empty. Throws InvalidInput (sizes). Threading: pure.
CosegEvaluation evaluateCoseg(const ShapeSet& set, const std::vector<std::size_t>& idx, const CosegResult& result);

// Per-face cluster ids -> a Labeling with names part0..part{L-1} (the label ids are the clusters),
// or names[k] when names has at least numLabels entries (guided mode).
Labeling cosegLabeling(const std::vector<int>& faceLabels, int numLabels, const std::vector<std::string>& names = {});

// The run-level part of report.json: labels, seed, segments, sigma, eigenvalues, cluster sizes
// and priors, notes, timings (per stage and total) and the options.
nlohmann::json cosegResultJson(const CosegResult& result, const CosegOptions& options);
// One shape's entry of report.json (status, warnings, segments, faces, up, cache use).
nlohmann::json cosegShapeJson(const CosegShapeResult& shape);

struct CosegOutputShape {
  std::string name;
  bool used = false;                         // took part in the co-segmentation
  std::string status;                        // "ok", why it was skipped, or why its files were not written
  std::vector<std::filesystem::path> files;  // written (empty when skipped or failed)
};

struct CosegOutputResult {
  std::filesystem::path report;          // outDir / "report.json"
  std::vector<CosegOutputShape> shapes;  // input order
  int written = 0;                       // shapes whose label files were written
};

// meshes[i] is the mesh of result.shapes[i] (nullptr for a shape that was not loaded). `extra`
// is merged into report.json at the top level (e.g. "folder", "seconds"). Creates outDir.
// Throws IoError when outDir cannot be created or report.json cannot be written; InvalidInput
// when meshes and result.shapes differ in size.
CosegOutputResult writeCosegOutput(const std::filesystem::path& outDir, const std::vector<const Mesh*>& meshes,
                                   const CosegResult& result, const CosegOptions& options,
                                   const nlohmann::json& extra = nlohmann::json::object());

// Every L of a range at once (`partscope-cli coseg --labels A-B`, the app's "Try every L up to"), to
// choose L by. One run of cosegment per L in [from, to], each written with writeCosegOutput to
// outDir/L<L>; the descriptors and segments do not depend on L, so with a cache folder only the first
// run computes them. A table that needs no ground truth comes back per run, and is written last to
// outDir/sweep.json (atomically): the clusters made, their sizes and the shapes each is in, how many
// are in fewer than half of the used shapes (L above the parts the set shares), the models' fit
// (CosegResult::modelLogLikelihood), the time. When the set has ground truth (loaded with its
// labels), each run is also scored as evaluateCoseg does. onRun is called after each run.
struct CosegSweepRun {
  int labelsRequested = 0;
  int labels = 0;    // clusters made
  int segments = 0;  // candidate segments of the set
  int usedShapes = 0;
  int rareClusters = 0;  // clusters in fewer than half of the used shapes
  double modelLogLikelihood = 0.0;
  std::vector<int> clusterSizes, clusterShapes;
  double seconds = 0.0;
  std::filesystem::path folder;                           // outDir / "L<L>"
  int scored = 0;                                         // shapes with ground truth (0: no agreement below)
  double initialAgreement = 0.0, refinedAgreement = 0.0;  // eq. 4.12, one matching for the set, in [0, 1]
};
struct CosegSweepResult {
  std::vector<CosegSweepRun> runs;
  std::filesystem::path table;  // outDir / "sweep.json"
};
// options.numLabels is replaced by each L. Pre: 1 <= from <= to <= from + 15 (InvalidInput otherwise);
// not guided. Throws as cosegment and writeCosegOutput; Cancelled (the folders of the L already done stay,
// each complete with its report.json; the L being computed and sweep.json are not written).
CosegSweepResult cosegmentLabelRange(const ShapeSet& set, CosegOptions options, int from, int to,
                                     const std::filesystem::path& outDir,
                                     const nlohmann::json& extra = nlohmann::json::object(),
                                     const RunControl& control = {},
                                     const std::function<void(const CosegSweepRun&)>& onRun = {});

}  // namespace partscope
