// partscope-cli coseg / eval coseg: unsupervised co-segmentation of a folder of shapes (thesis
// chapter 4) and its evaluation against ground-truth labels (eq. 4.12, Table 4.1, Figure 4.8).
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "cli.h"
#include "eval/labeling_accuracy.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/coseg/coseg.h"
#include "methods/coseg/coseg_output.h"
#include "methods/coseg/shape_segments.h"
#include "methods/supervised/supervised.h"
#include "util/atomic_file.h"
#include "util/png_plot.h"
#include "util/errors.h"

namespace partscope::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The flags optionsFrom reads (every co-segmentation command accepts them), plus a command's own; --guidance,
// which only a guided run uses, is among the own flags of the commands that make one.
std::vector<std::string> withMethodFlags(std::vector<std::string> own) {
  for (const char* f : {"labels",
                        "initial-only",
                        "seed",
                        "cache",
                        "no-cache",
                        "bandwidth",
                        "min-segment-area",
                        "sigma-scale",
                        "sigma-neighbour",
                        "diffusion-dims",
                        "diffusion-time",
                        "local-scaling",
                        "data-weight",
                        "smoothness-weight",
                        "min-cluster-fraction",
                        "min-cluster-coverage",
                        "segment-features",
                        "upright",
                        "descriptors",
                        "orientation",
                        "snap-up",
                        "clustering",
                        "refine-rounds",
                        "gaussian-components",
                        "rich-model-dims",
                        "ensemble",
                        "ensemble-mode",
                        "map-samples",
                        "map-seed",
                        "map-draw",
                        "bagging",
                        "overcluster",
                        "convex-scale",
                        "data-term",
                        "balance-terms",
                        "axis-angle",
                        "merge-opposite-sides",
                        "segment-context",
                        "position-features",
                        "refine-segments",
                        "map-affinity",
                        "shape-adapted-models",
                        "synchronize-labels"})
    own.emplace_back(f);
  return own;
}

// The value-less options among those (every co-segmentation command takes them), plus a command's own.
std::vector<std::string> withMethodSwitches(std::vector<std::string> own) {
  for (const char* f :
       {"initial-only", "no-cache", "snap-up", "balance-terms", "axis-angle", "merge-opposite-sides", "segment-context",
        "synchronize-labels", "position-features", "refine-segments", "map-affinity", "shape-adapted-models"})
    own.emplace_back(f);
  return own;
}

// labelsOptional: guided runs take L from the examples' vocabulary when --labels is absent
// (numLabels is then left at 0 for the caller to set).
// givenLabels > 0: L is that (a sweep over several L), and --labels is not read.
CosegOptions optionsFrom(const Args& args, const fs::path& defaultCache, bool labelsOptional = false,
                         int givenLabels = 0) {
  CosegOptions o;
  const int L = givenLabels > 0 ? givenLabels : args.int32Value("labels", labelsOptional ? 0 : -1);
  if (L < 1 && !(labelsOptional && L == 0 && !args.value("labels"))) throw UsageError("--labels L (>= 1) is required");
  o.numLabels = L;
  o.seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  o.refine = !args.flag("initial-only");
  // Method parameters (defaults are the fixed values used for every class in docs/RESULTS.md (co-segmentation)).
  o.meanShiftBandwidth = args.doubleValue("bandwidth", o.meanShiftBandwidth);
  o.minSegmentArea = args.doubleValue("min-segment-area", o.minSegmentArea);
  o.diffusion.sigmaScale = args.doubleValue("sigma-scale", o.diffusion.sigmaScale);
  o.diffusion.sigmaNeighbour = args.int32Value("sigma-neighbour", o.diffusion.sigmaNeighbour);
  o.diffusion.dimensions = args.int32Value("diffusion-dims", o.diffusion.dimensions);
  if (o.diffusion.dimensions < 1) throw UsageError("--diffusion-dims must be >= 1");
  o.diffusion.time = args.int32Value("diffusion-time", o.diffusion.time);
  if (o.diffusion.time < 0) throw UsageError("--diffusion-time must be >= 0");
  o.diffusion.localScalingNeighbour = args.int32Value("local-scaling", o.diffusion.localScalingNeighbour);
  if (o.diffusion.localScalingNeighbour < 0) throw UsageError("--local-scaling K must be >= 0 (0 = global sigma)");
  o.dataWeight = args.doubleValue("data-weight", o.dataWeight);
  o.minClusterFraction = args.doubleValue("min-cluster-fraction", o.minClusterFraction);
  o.minClusterCoverage = args.doubleValue("min-cluster-coverage", o.minClusterCoverage);
  o.smoothnessWeight = args.doubleValue("smoothness-weight", o.smoothnessWeight);
  o.refineRounds = args.int32Value("refine-rounds", o.refineRounds);
  o.balanceDissimilarityTerms = args.flag("balance-terms");
  o.descriptors.normalAxisAngle = args.flag("axis-angle");
  o.mergeOppositeSides = args.flag("merge-opposite-sides");
  o.segmentContext = args.flag("segment-context");
  o.synchronizeLabels = args.flag("synchronize-labels");
  o.positionFeatures = args.flag("position-features");
  o.mapAffinity = args.flag("map-affinity");
  // The maps' options mean something to a --map-affinity run only: elsewhere they are refused, not ignored.
  if (!o.mapAffinity && (args.value("map-samples") || args.value("map-seed") || args.value("map-draw")))
    throw UsageError("--map-samples, --map-seed and --map-draw need --map-affinity");
  o.mapSamples = args.int32Value("map-samples", o.mapSamples);
  if (o.mapSamples < o.mapOptions.finalSize)
    throw UsageError("--map-samples N must be >= " + std::to_string(o.mapOptions.finalSize) +
                     " (the functional map's final size)");
  o.mapDraw = choice<CosegOptions::MapDraw>(
      args, "map-draw", "random", {{"random", CosegOptions::MapDraw::Random}, {"even", CosegOptions::MapDraw::Even}});
  const long long mapSeed = args.intValue("map-seed", 0);
  if (mapSeed < 0) throw UsageError("--map-seed N must be >= 0 (0 = the run's seed)");
  o.mapSeed = static_cast<std::uint64_t>(mapSeed);
  if (o.mapSeed != 0 && o.mapDraw == CosegOptions::MapDraw::Even)
    throw UsageError("--map-seed has no effect with --map-draw even (the even draw has no seed)");
  o.shapeAdaptedModels = args.flag("shape-adapted-models");
  if (args.flag("refine-segments")) o.refineUnit = CosegOptions::RefineUnit::Segments;
  if (o.refineRounds < 1) throw UsageError("--refine-rounds must be >= 1");
  o.gaussian.components = args.int32Value("gaussian-components", o.gaussian.components);
  if (o.gaussian.components < 1) throw UsageError("--gaussian-components K must be >= 1 (1 = the thesis)");
  o.richModelDimensions = args.int32Value("rich-model-dims", o.richModelDimensions);
  if (o.richModelDimensions < 0) throw UsageError("--rich-model-dims K must be >= 0 (0 = the thesis)");
  o.overclusterFactor = args.int32Value("overcluster", o.overclusterFactor);
  if (o.overclusterFactor < 1) throw UsageError("--overcluster F must be >= 1 (1 = the thesis)");
  o.convexAngleScale = args.doubleValue("convex-scale", o.convexAngleScale);
  if (!(o.convexAngleScale > 0.0 && o.convexAngleScale <= 1.0))
    throw UsageError("--convex-scale F must be in (0, 1] (1 = the thesis)");
  o.ensembleRuns = args.int32Value("ensemble", o.ensembleRuns);
  if (o.ensembleRuns < 1) throw UsageError("--ensemble N must be >= 1 (1 = one run)");
  o.ensembleMode = choice<CosegOptions::EnsembleMode>(
      args, "ensemble-mode", "vote",
      {{"vote", CosegOptions::EnsembleMode::Vote}, {"medoid", CosegOptions::EnsembleMode::Medoid}});
  o.baggingRounds = args.int32Value("bagging", o.baggingRounds);
  if (o.baggingRounds < 0) throw UsageError("--bagging N must be >= 0 (0 = off)");
  using C = CosegOptions;
  o.dataTerm = choice<C::DataTerm>(args, "data-term", "gaussian",
                                   {{"gaussian", C::DataTerm::Gaussian}, {"self-trained", C::DataTerm::SelfTrained}});
  o.descriptors.upright.method = choice<CosegUprightMethod>(args, "upright", "pca",
                                                            {{"pca", CosegUprightMethod::PrincipalAxis},
                                                             {"stability", CosegUprightMethod::Stability},
                                                             {"y", CosegUprightMethod::FileY}});
  o.coalignSet = choice<bool>(args, "orientation", "per-shape", {{"coaligned", true}, {"per-shape", false}});
  o.snapUpToFileAxes = args.flag("snap-up");
  o.clustering = choice<C::Clustering>(args, "clustering", "linkage",
                                       {{"linkage", C::Clustering::CentroidLinkage},
                                        {"kmeans", C::Clustering::KMeans},
                                        {"ward", C::Clustering::Ward},
                                        {"spectral", C::Clustering::Spectral},
                                        {"matches", C::Clustering::Matches},
                                        {"subspace", C::Clustering::Subspace}});
  o.descriptors.set = choice<CosegDescriptorSet>(args, "descriptors", "thesis",
                                                 {{"thesis", CosegDescriptorSet::Thesis},
                                                  {"intrinsic", CosegDescriptorSet::Intrinsic},
                                                  {"mixed", CosegDescriptorSet::Mixed}});
  o.segmentFeatures = choice<C::SegmentFeatures>(args, "segment-features", "thesis",
                                                 {{"thesis", C::SegmentFeatures::Thesis},
                                                  {"supervised", C::SegmentFeatures::Supervised},
                                                  {"both", C::SegmentFeatures::Both}});
  o.guidance = choice<C::Guidance>(args, "guidance", "propagate",
                                   {{"propagate", C::Guidance::Propagate}, {"nearest", C::Guidance::Nearest}});
  if (args.flag("no-cache"))
    o.cacheFolder.clear();
  else
    o.cacheFolder = args.valueOr("cache", defaultCache.string());
  return o;
}

// coseg DIR --labels A-B: the method once per L in [A, B], into OUTDIR/L<L>/ each, with a table to choose L by
// (no ground truth needed): the clusters made, their sizes, how many are in fewer than half of the shapes (a
// sign that L is above the parts the set shares), the models' fit (eq. 4.7-4.8) and the time. The descriptors
// and segments are computed once (the cache); OUTDIR/sweep.json holds the table.
int runCosegSweep(const Args& args, const fs::path& dir, const fs::path& outDir, const std::string& range) {
  const auto dash = range.find('-');
  int from = 0, to = 0;
  try {
    std::size_t a = 0, b = 0;
    from = std::stoi(range.substr(0, dash), &a);
    to = std::stoi(range.substr(dash + 1), &b);
    if (a != dash || b != range.size() - dash - 1) from = 0;
  } catch (const std::exception&) {
    from = 0;
  }
  if (from < 1 || to < from || to - from > 15)
    throw UsageError("--labels A-B needs 1 <= A <= B <= A + 15 (e.g. 2-6), not '" + range + "'");
  if (args.flag("guided")) throw UsageError("--guided takes its L from the examples: give one --labels L, not a range");
  const auto t0 = Clock::now();
  ShapeSetOptions so;
  so.loadLabels = false;
  const ShapeSet set = loadShapeSet(dir, so);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + dir.string());
  std::printf("%4s %8s %9s %11s %15s %8s  %s\n", "L", "clusters", "segments", "in < half", "log-likelihood", "seconds",
              "cluster sizes (segments)");
  const CosegSweepResult sweep = cosegmentLabelRange(
      set, optionsFrom(args, outDir / ".cache", false, from), from, to, outDir, {{"folder", dir.string()}}, {},
      [](const CosegSweepRun& run) {
        std::string sizes;
        for (int c : run.clusterSizes) sizes += (sizes.empty() ? "" : " ") + std::to_string(c);
        std::printf("%4d %8d %9d %11d %15.4f %8.2f  %s\n", run.labelsRequested, run.labels, run.segments,
                    run.rareClusters, run.modelLogLikelihood, run.seconds, sizes.c_str());
      });
  std::printf("co-segmented %s with L = %d..%d in %.2f s: one folder per L in %s (table: %s)\n", dir.string().c_str(),
              from, to, since(t0), outDir.string().c_str(), sweep.table.string().c_str());
  return 0;
}

int runCoseg(const Args& args) {
  args.rejectUnknown(withMethodFlags({"out", "guided", "guidance"}));
  if (!args.flag("guided") && args.value("guidance"))
    throw UsageError("--guidance chooses how a --guided run carries the labels; this run is not --guided");
  const fs::path dir = args.positional(0, "DIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out OUTDIR is required");
  const fs::path outDir = *out;
  requireOutputOutsideFolder(dir, outDir, "coseg");
  if (const auto labels = args.value("labels"); labels && labels->find('-', 1) != std::string::npos)
    return runCosegSweep(args, dir, outDir, *labels);
  const bool guided = args.flag("guided");
  CosegOptions o = optionsFrom(args, outDir / ".cache", guided);
  const auto t0 = Clock::now();
  ShapeSetOptions so;
  so.loadLabels = guided;
  const ShapeSet set = loadShapeSet(dir, so);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + dir.string());
  if (guided) setGuidedLabels(o, set, dir);  // InvalidInput: no labelled shape, or --labels too few
  const CosegResult r = cosegment(cosegInputs(set, guided), o);
  const CosegOutputResult written =
      writeCosegOutput(outDir, cosegMeshes(set), r, o, {{"folder", dir.string()}, {"seconds", since(t0)}});
  int used = 0;
  for (const auto& s : r.shapes) used += s.used;
  int examples = 0;
  for (const auto& s : r.shapes) examples += s.example;
  std::printf("co-segmented %d of %zu shapes into %d labels (%d segments%s) in %.2f s; report: %s\n", used,
              r.shapes.size(), r.numLabels, r.numSegments,
              r.guided ? (", guided by " + std::to_string(examples) + " labelled shapes").c_str() : "", since(t0),
              (outDir / "report.json").string().c_str());
  for (const auto& s : written.shapes)
    if (s.status != "ok") std::printf("  %s: %s\n", s.name.c_str(), s.status.c_str());
  return 0;
}

// One row per candidate segment of the set: its shape, area fraction, cluster, area-majority
// ground-truth label and that label's share of the segment, and its diffusion coordinates. This is
// what the segment oracle and the clustering see, for finding where a class loses accuracy.
// `nearest` is the row (0-based, header excluded) of the most similar segment of another shape;
// `refined` is the refined label covering most of the segment's area and `refined_share` its share.
std::string segmentsCsv(const ShapeSet& set, const std::vector<std::size_t>& idx, const CosegResult& r) {
  std::ostringstream csv;
  csv.precision(12);
  csv << "shape,segment,area_fraction,cluster,truth,truth_share,nearest";
  for (Eigen::Index d = 0; d < r.embedding.cols(); ++d) csv << ",x" << d;
  csv << ",refined,refined_share\n";
  int g = 0;  // set segment index (segments are numbered shape by shape, in input order)
  for (std::size_t k = 0; k < r.shapes.size(); ++k) {
    const CosegShapeResult& s = r.shapes[k];
    if (!s.used) continue;
    const ShapeEntry& e = set.shapes[idx[k]];
    const int T = static_cast<int>(set.vocabulary.size());
    std::vector<Eigen::VectorXd> truthArea(s.numSegments, Eigen::VectorXd::Zero(T + 1));
    std::vector<Eigen::VectorXd> refinedArea(s.numSegments, Eigen::VectorXd::Zero(std::max(1, r.numLabels)));
    const double total = e.mesh.totalArea() > 0.0 ? e.mesh.totalArea() : 1.0;
    for (std::size_t f = 0; f < s.segments.size(); ++f) {
      const int t = e.labels && e.labels->faceLabels[f] >= 0 ? e.labels->faceLabels[f] : T;  // T = unlabelled
      const double a = e.mesh.faceAreas()[static_cast<Eigen::Index>(f)];
      truthArea[s.segments[f]][t] += a;
      refinedArea[s.segments[f]][s.refinedLabels[f]] += a;
    }
    for (int seg = 0; seg < s.numSegments; ++seg, ++g) {
      Eigen::Index best = 0;
      const double area = truthArea[seg].sum();
      truthArea[seg].maxCoeff(&best);
      const std::string truth = best < T ? set.vocabulary[static_cast<std::size_t>(best)] : std::string("-");
      csv << s.name << "," << seg << "," << area / total << "," << r.segmentCluster[static_cast<std::size_t>(g)] << ","
          << truth << "," << (area > 0.0 ? truthArea[seg][best] / area : 0.0) << ","
          << (static_cast<std::size_t>(g) < r.segmentNearest.size() ? r.segmentNearest[static_cast<std::size_t>(g)]
                                                                    : -1);
      for (Eigen::Index d = 0; d < r.embedding.cols(); ++d)
        csv << "," << (g < r.embedding.rows() ? r.embedding(g, d) : 0.0);
      // The refined label covering most of the segment, and its share: does stage 5 move whole
      // segments or erode them?
      Eigen::Index ref = 0;
      refinedArea[seg].maxCoeff(&ref);
      csv << "," << ref << "," << (area > 0.0 ? refinedArea[seg][ref] / area : 0.0) << "\n";
    }
  }
  return csv.str();
}

std::string svgPlot(const std::vector<std::pair<int, double>>& pts, const std::string& title) {
  const double W = 480, H = 320, m = 40;
  int xmax = 2;
  for (auto& p : pts) xmax = std::max(xmax, p.first);
  auto X = [&](double x) { return m + (x - 2) / std::max(1, xmax - 2) * (W - 2 * m); };
  auto Y = [&](double y) { return H - m - y / 100.0 * (H - 2 * m); };
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << m << "' y='20' font-size='14'>" << title
    << "</text>\n<line x1='" << m << "' y1='" << H - m << "' x2='" << W - m << "' y2='" << H - m
    << "' stroke='black'/>\n"
    << "<line x1='" << m << "' y1='" << m << "' x2='" << m << "' y2='" << H - m << "' stroke='black'/>\n";
  for (int y = 0; y <= 100; y += 25) s << "<text x='5' y='" << Y(y) + 4 << "' font-size='10'>" << y << "%</text>\n";
  for (auto& p : pts)
    s << "<text x='" << X(p.first) - 4 << "' y='" << H - m + 14 << "' font-size='10'>" << p.first << "</text>\n";
  s << "<polyline fill='none' stroke='steelblue' stroke-width='2' points='";
  for (auto& p : pts) s << X(p.first) << "," << Y(p.second) << " ";
  s << "'/>\n</svg>\n";
  return s.str();
}

int runEvalCoseg(const Args& args) {
  args.rejectUnknown(withMethodFlags({"json", "set-sizes", "csv", "svg", "png", "segments-csv", "oracle-stage3"}));
  const fs::path dir = args.positional(0, "DIR");
  CosegOptions o = optionsFrom(args, CosegDescriptorCache::defaultFolder());
  const auto t0 = Clock::now();
  const ShapeSet set = loadShapeSet(dir);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + dir.string());
  if (set.vocabulary.empty()) throw InvalidInput("no ground-truth labels found in " + dir.string());

  if (args.flag("set-sizes")) {
    // Initial labeling only (as Figure 4.8), shapes added one at a time in a seeded order.
    o.refine = false;
    std::vector<std::size_t> order(set.shapes.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::mt19937_64 rng(o.seed);
    std::shuffle(order.begin(), order.end(), rng);
    std::ostringstream csv;
    csv << "set_size,initial_accuracy_percent,added_shape\n";
    std::vector<std::pair<int, double>> pts;
    for (std::size_t k = 2; k <= order.size(); ++k) {
      std::vector<std::size_t> idx(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
      std::vector<CosegInputShape> in;
      for (std::size_t i : idx)
        in.push_back({set.shapes[i].name, set.shapes[i].loaded ? &set.shapes[i].mesh : nullptr, set.shapes[i].error});
      const CosegResult r = cosegment(in, o);
      const CosegEvaluation ev = evaluateCoseg(set, idx, r);
      csv << k << "," << 100.0 * ev.initial.mean << "," << set.shapes[idx.back()].name << "\n";
      pts.emplace_back(static_cast<int>(k), 100.0 * ev.initial.mean);
    }
    if (auto file = args.value("csv"))
      writeTextFileAtomically(*file, csv.str());
    else
      std::fputs(csv.str().c_str(), stdout);
    if (auto file = args.value("svg"))
      writeTextFileAtomically(*file, svgPlot(pts, "initial accuracy vs set size: " + dir.filename().string()));
    if (auto file = args.value("png"))
      percentLinePlot(pts, "INITIAL ACCURACY VS SET SIZE: " + dir.filename().string()).writePng(*file);
    return 0;
  }

  std::vector<std::size_t> idx(set.shapes.size());
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  // --oracle-stage3 (diagnostic, uses the truth): each segment's cluster is its area-majority
  // ground-truth label, then stages 4-5 run on every shape (CosegOptions::exampleSegmentsOnly).
  const bool oracle = args.flag("oracle-stage3");
  if (oracle) {
    if (o.numLabels < static_cast<int>(set.vocabulary.size()))
      throw UsageError("--oracle-stage3 needs --labels >= the " + std::to_string(set.vocabulary.size()) +
                       " ground-truth labels of " + dir.string());
    o.exampleSegmentsOnly = true;
  }
  const CosegResult r = cosegment(cosegInputs(set, oracle), o);
  const CosegEvaluation ev = evaluateCoseg(set, idx, r);
  const double seconds = since(t0);
  if (auto file = args.value("segments-csv")) writeTextFileAtomically(*file, segmentsCsv(set, idx, r));
  if (args.flag("json")) {
    nlohmann::json j = cosegResultJson(r, o);
    j["folder"] = dir.string();
    j["truth_labels"] = set.vocabulary;
    j["initial_mean"] = 100.0 * ev.initial.mean;
    j["refined_mean"] = 100.0 * ev.refined.mean;
    j["segment_oracle_mean"] = 100.0 * ev.segmentOracleMean;
    j["initial_mean_iou"] = 100.0 * ev.initialIouMean;
    j["refined_mean_iou"] = 100.0 * ev.refinedIouMean;
    j["matching"] = ev.refined.foundToTruth;
    j["shapes"] = nlohmann::json::array();
    std::size_t e = 0;
    for (std::size_t k = 0; k < r.shapes.size(); ++k) {
      nlohmann::json sj = cosegShapeJson(r.shapes[k]);
      if (e < ev.evaluated.size() && ev.evaluated[e] == k) {
        sj["initial"] = 100.0 * ev.initial.perShape[e];
        sj["refined"] = 100.0 * ev.refined.perShape[e];
        sj["segment_oracle"] = 100.0 * ev.segmentOracle[e];
        if (e < ev.refinedIou.size()) {
          sj["initial_iou"] = 100.0 * ev.initialIou[e];
          sj["refined_iou"] = 100.0 * ev.refinedIou[e];
        }
        ++e;
      }
      j["shapes"].push_back(sj);
    }
    j["seconds"] = seconds;
    printJson(j.dump(2));
    return 0;
  }
  std::printf("%s: %zu shapes evaluated, L = %d, %d segments, sigma %.4g\n", dir.string().c_str(), ev.evaluated.size(),
              r.numLabels, r.numSegments, r.sigma);
  const bool iou = ev.refinedIou.size() == ev.evaluated.size();  // the set has a vocabulary
  std::printf("  %-16s %10s %10s %14s %14s\n", "shape", "initial %", "refined %", "initial mIoU %", "refined mIoU %");
  for (std::size_t e = 0; e < ev.evaluated.size(); ++e)
    std::printf("  %s %10.1f %10.1f %14.1f %14.1f\n", padRight(r.shapes[ev.evaluated[e]].name, 16).c_str(),
                100.0 * ev.initial.perShape[e], 100.0 * ev.refined.perShape[e], iou ? 100.0 * ev.initialIou[e] : 0.0,
                iou ? 100.0 * ev.refinedIou[e] : 0.0);
  std::printf("  %-16s %10.1f %10.1f %14.1f %14.1f\n", "mean", 100.0 * ev.initial.mean, 100.0 * ev.refined.mean,
              100.0 * ev.initialIouMean, 100.0 * ev.refinedIouMean);
  for (const auto& s : r.shapes)
    if (!s.used) std::printf("  skipped %s: %s\n", s.name.c_str(), s.status.c_str());
  for (const auto& t : r.timings) std::printf("  %-26s %8.2f s\n", t.stage.c_str(), t.seconds);
  std::printf("  total %.2f s\n", seconds);
  return 0;
}

// eval guided: K labelled shapes per run (a seeded permutation with seed = run number), the other
// shapes co-segmented in guided mode and scored by eq. 4.12 with the label names known (identity
// map, no Hungarian matching). --baseline supervised also trains the chapter 3 classifiers on the
// same K shapes (defaults, label context on from two shapes, no pair classifier: single-shape
// labeling) and labels the same shapes (docs/RESULTS.md, "Co-segmentation guided by a few labelled shapes").
struct GuidedScore {
  double initial = 0.0, refined = 0.0, supervised = 0.0;  // fractions
};

// The chapter 3 classifiers trained on `examples` alone (the trainer leaves out the labels no example
// uses). setId[k] = set vocabulary id of the model's label k.
SupervisedModel trainOnExamples(const ShapeSet& set, const std::vector<std::size_t>& examples,
                                const std::vector<FaceDescriptors>& desc, const FaceDescriptorOptions& fo,
                                std::uint64_t seed, std::vector<int>& setId) {
  std::vector<TrainingShape> train;
  std::vector<FaceDescriptors> trainDesc;
  for (std::size_t i : examples) {
    const ShapeEntry& e = set.shapes[i];
    train.push_back({e.name, &e.mesh, &*e.labels});
    trainDesc.push_back(desc[i]);
  }
  SupervisedTrainOptions to;
  to.descriptors = fo;
  to.trainPairClassifier = false;
  to.seed = seed;
  SupervisedModel model = trainSupervised(train, set.vocabulary, to, trainDesc).model;
  setId.clear();
  for (const std::string& name : model.labels)
    setId.push_back(
        static_cast<int>(std::find(set.vocabulary.begin(), set.vocabulary.end(), name) - set.vocabulary.begin()));
  return model;
}

int runEvalGuided(const Args& args) {
  args.rejectUnknown(withMethodFlags({"json", "examples", "runs", "baseline", "guidance"}));
  const fs::path dir = args.positional(0, "CLASSDIR");
  CosegOptions o = optionsFrom(args, CosegDescriptorCache::defaultFolder(), true);
  const int K = args.int32Value("examples", 1);
  const int runs = args.int32Value("runs", 5);
  if (K < 1) throw UsageError("--examples K must be >= 1");
  if (runs < 1) throw UsageError("--runs must be >= 1");
  const bool withSupervised = choice<bool>(args, "baseline", "none", {{"none", false}, {"supervised", true}});
  const bool json = args.flag("json");
  const auto t0 = Clock::now();
  const ShapeSet set = loadShapeSet(dir);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + dir.string());
  setGuidedLabels(o, set, dir);
  std::vector<std::size_t> labelled;
  for (std::size_t i = 0; i < set.shapes.size(); ++i)
    if (set.shapes[i].loaded && set.shapes[i].labels) labelled.push_back(i);
  if (static_cast<long long>(labelled.size()) <= K)
    throw InvalidInput(dir.string() + ": " + std::to_string(labelled.size()) + " labelled shapes, --examples " +
                       std::to_string(K) + " leaves none to label");
  std::vector<FaceDescriptors> desc(set.shapes.size());
  FaceDescriptorOptions fo;  // the defaults of `train`, cached with the co-segmentation descriptors
  fo.cacheDir = o.cacheFolder;
  fo.seed = o.seed;
  if (withSupervised)
    for (std::size_t i : labelled) desc[i] = computeFaceDescriptors(set.shapes[i].mesh, fo);

  nlohmann::json jr = nlohmann::json::array();
  GuidedScore sum;
  int supervisedRuns = 0;
  for (long long run = 1; run <= runs; ++run) {
    std::vector<std::size_t> perm = labelled;  // own Fisher-Yates: independent of the standard library
    std::mt19937_64 rng(static_cast<std::uint64_t>(run));
    for (std::size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[rng() % k]);
    const std::vector<std::size_t> examples(perm.begin(), perm.begin() + K);
    std::vector<CosegInputShape> in = cosegInputs(set);
    for (std::size_t i : examples) in[i].exampleLabels = &set.shapes[i].labels->faceLabels;
    const CosegResult r = cosegment(in, o);
    std::vector<int> setId;
    std::optional<SupervisedModel> model;
    std::string supervisedError;
    if (withSupervised) try {
        model = trainOnExamples(set, examples, desc, fo, static_cast<std::uint64_t>(run), setId);
      } catch (const InvalidInput& e) {
        supervisedError = e.what();  // e.g. the examples use one label only: no model to score
      }

    std::vector<int> identity(
        static_cast<std::size_t>(std::max<int>(r.numLabels, static_cast<int>(set.vocabulary.size()))));
    std::iota(identity.begin(), identity.end(), 0);
    nlohmann::json shapes = nlohmann::json::array();
    GuidedScore mean;
    int scored = 0;
    for (std::size_t i : labelled) {
      if (std::find(examples.begin(), examples.end(), i) != examples.end()) continue;
      const CosegShapeResult& sr = r.shapes[i];
      const ShapeEntry& e = set.shapes[i];
      const std::vector<int>& truth = e.labels->faceLabels;
      nlohmann::json sj = {{"name", e.name}, {"used", sr.used}};
      GuidedScore g;  // a shape the method skipped scores 0, so skips cannot raise the mean
      if (sr.used) {
        g.initial = labelingAccuracy(e.mesh.faceAreas(), sr.initialLabels, truth, identity);
        g.refined = labelingAccuracy(e.mesh.faceAreas(), sr.refinedLabels, truth, identity);
      }
      if (model) {
        const Eigen::MatrixXd p = labelProbabilities(*model, e.mesh, desc[i]);
        std::vector<int> lab = labelShape(*model, e.mesh, p, model->weights);
        for (int& l : lab) l = l < 0 ? -1 : setId[static_cast<std::size_t>(l)];
        g.supervised = labelingAccuracy(e.mesh.faceAreas(), lab, truth, identity);
        sj["supervised"] = 100.0 * g.supervised;
      }
      sj["initial"] = 100.0 * g.initial;
      sj["refined"] = 100.0 * g.refined;
      mean.initial += g.initial;
      mean.refined += g.refined;
      mean.supervised += g.supervised;
      ++scored;
      shapes.push_back(sj);
    }
    mean.initial /= scored;
    mean.refined /= scored;
    mean.supervised /= scored;
    sum.initial += mean.initial;
    sum.refined += mean.refined;
    if (model) {
      sum.supervised += mean.supervised;
      ++supervisedRuns;
    }
    nlohmann::json one = {{"run", run}, {"initial_mean", 100.0 * mean.initial}, {"refined_mean", 100.0 * mean.refined}};
    if (model) one["supervised_mean"] = 100.0 * mean.supervised;
    if (!supervisedError.empty()) one["supervised_error"] = supervisedError;
    one["examples"] = nlohmann::json::array();
    for (std::size_t i : examples) one["examples"].push_back(set.shapes[i].name);
    one["shapes"] = shapes;
    one["notes"] = r.notes;
    if (!json) {
      std::printf("run %lld, examples %s: guided initial %.1f%%, refined %.1f%%", run, one["examples"].dump().c_str(),
                  100.0 * mean.initial, 100.0 * mean.refined);
      if (model) std::printf(", supervised %.1f%%", 100.0 * mean.supervised);
      if (!supervisedError.empty()) std::printf(" (no supervised model: %s)", supervisedError.c_str());
      std::printf("\n");
    }
    jr.push_back(std::move(one));
  }
  const double R = static_cast<double>(runs);
  if (json) {
    const nlohmann::json j = {
        {"folder", dir.string()},
        {"labels", set.vocabulary},
        {"examples", K},
        {"guidance", o.guidance == CosegOptions::Guidance::Nearest ? "nearest" : "propagate"},
        {"initial_mean", 100.0 * sum.initial / R},
        {"refined_mean", 100.0 * sum.refined / R},
        // Over the runs whose examples could train a model (supervised_runs of them).
        {"supervised_mean",
         supervisedRuns > 0 ? nlohmann::json(100.0 * sum.supervised / supervisedRuns) : nlohmann::json()},
        {"supervised_runs", supervisedRuns},
        {"runs", jr},
        {"seconds", since(t0)}};
    printJson(j.dump(2));
    return 0;
  }
  std::printf("%s, %d labelled shape(s), %d runs: guided initial %.1f%%, refined %.1f%%", dir.string().c_str(), K, runs,
              100.0 * sum.initial / R, 100.0 * sum.refined / R);
  if (supervisedRuns > 0)
    std::printf(", supervised (same examples) %.1f%% over %d runs", 100.0 * sum.supervised / supervisedRuns,
                supervisedRuns);
  std::printf("; %.1f s\n", since(t0));
  return 0;
}

// The options of `segments`, checked with their names.
ShapeSegmentOptions segmentOptionsFrom(const Args& args) {
  ShapeSegmentOptions so;
  so.bandwidth = args.doubleValue("bandwidth", so.bandwidth);
  if (!(so.bandwidth > 0.0 && so.bandwidth <= 1.0)) throw UsageError("--bandwidth F must be in (0, 1]");
  const double minArea = args.doubleValue("min-area", 100.0 * so.minSegmentArea);
  if (!(minArea >= 0.0 && minArea < 100.0)) throw UsageError("--min-area PERCENT must be in [0, 100)");
  so.minSegmentArea = minArea / 100.0;
  so.maxSegments = args.int32Value("max-segments", so.maxSegments);
  if (so.maxSegments < 1) throw UsageError("--max-segments N must be >= 1");
  so.descriptors.upright.method = choice<CosegUprightMethod>(args, "upright", "pca",
                                                             {{"pca", CosegUprightMethod::PrincipalAxis},
                                                              {"stability", CosegUprightMethod::Stability},
                                                              {"y", CosegUprightMethod::FileY}});
  const long long seed = args.intValue("seed", 1);
  if (seed < 0) throw UsageError("--seed N must be >= 0");
  so.descriptors.sdf.seed = static_cast<std::uint64_t>(seed);
  return so;
}

// segments DIR --out OUTDIR: every mesh of the folder (segmentFolder), skipped ones named on stderr.
int runSegmentsFolder(const Args& args, const fs::path& dir, const fs::path& outDir) {
  const ShapeSegmentOptions so = segmentOptionsFrom(args);
  const auto t0 = Clock::now();
  const FolderSegmentsReport report = segmentFolder(dir, outDir, so);
  printSkipped(report.skipped);
  if (report.written.empty()) throw InvalidInput(dir.string() + ": no mesh could be segmented (see above)");
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (args.flag("json")) {
    nlohmann::json shapes = nlohmann::json::array(), skipped = nlohmann::json::array();
    for (const auto& w : report.written)
      shapes.push_back({{"name", w.name},
                        {"out", w.out.string()},
                        {"faces", w.faces},
                        {"segments", w.segments},
                        {"seconds", w.seconds}});
    for (const auto& [name, why] : report.skipped) skipped.push_back({{"name", name}, {"why", why}});
    printJson(nlohmann::json{
        {"folder", dir.string()},
        {"out", outDir.string()},
        {"shapes", shapes},
        {"skipped", skipped},
        {"seconds",
         seconds}}.dump(2));
    return 0;
  }
  for (const auto& w : report.written)
    std::printf("%s: %d faces, %d segments in %.2f s -> %s\n", w.name.c_str(), w.faces, w.segments, w.seconds,
                w.out.string().c_str());
  std::printf("segmented %zu meshes into %s in %.1f s%s\n", report.written.size(), outDir.string().c_str(), seconds,
              report.skipped.empty() ? "" : " (some skipped, see above)");
  return 0;
}

// segments: one shape's candidate segments (methods/coseg/shape_segments.h: the app's Segments tool) as a label file,
// one label per segment, for labelling whole segments elsewhere or as a starting point; or every mesh of a folder.
int runSegments(const Args& args) {
  args.rejectUnknown(
      {"out", "bandwidth", "min-area", "max-segments", "upright", "seed", "split", "like-threshold", "json"});
  const fs::path path = args.positional(0, "MESH");
  if (args.positional().size() > 1) throw UsageError("segments takes one MESH or one DIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE (or OUTDIR for a folder) is required: where the segments go");
  std::error_code ec;
  const std::vector<std::string> splits = args.values("split");
  if (fs::is_directory(path, ec)) {
    if (!splits.empty()) throw UsageError("--split N splits a segment of one MESH, not of a folder's meshes");
    return runSegmentsFolder(args, path, *out);
  }
  const ShapeSegmentOptions so = segmentOptionsFrom(args);
  SimilarSegmentOptions like;
  like.maxDissimilarity = args.doubleValue("like-threshold", like.maxDissimilarity);
  if (!(like.maxDissimilarity >= 0.0 && std::isfinite(like.maxDissimilarity)))
    throw UsageError("--like-threshold F must be >= 0");
  rejectOutputOverInputs("--out", *out, {path.string()});
  const MeshFile file = readMeshFile(path);
  const auto t0 = Clock::now();
  ShapeSegments r;
  try {
    r = segmentShape(file.mesh, so);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path.string() + ": " + e.what());
  }
  // --split N, in the order given: segment N (1-based, as the label "segment N") into finer pieces, as the Segments
  // tool's Shift+click; a later N counts the pieces of earlier splits.
  for (const std::string& text : splits) {
    char* end = nullptr;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || n < 1 || n > r.count)
      throw UsageError("--split " + text + ": no such segment (" + path.string() + " has segments 1-" +
                       std::to_string(r.count) + ")");
    r = splitSegment(file.mesh, r, static_cast<int>(n) - 1);
  }
  const std::vector<std::vector<int>> similar = similarSegments(file.mesh, r, like);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> area(static_cast<std::size_t>(r.count), 0.0);
  for (int f = 0; f < file.mesh.numFaces(); ++f)
    area[static_cast<std::size_t>(r.segments[static_cast<std::size_t>(f)])] += file.mesh.faceAreas()[f];
  writeLabels(*out, file.mesh, segmentLabeling(r));
  const double total = file.mesh.totalArea();
  if (args.flag("json")) {
    std::vector<double> percent;
    for (double a : area) percent.push_back(total > 0.0 ? 100.0 * a / total : 0.0);
    nlohmann::json likeJson = nlohmann::json::array();  // 1-based, as the labels "segment N"
    for (const std::vector<int>& v : similar) {
      nlohmann::json ids = nlohmann::json::array();
      for (int t : v) ids.push_back(t + 1);
      likeJson.push_back(ids);
    }
    const nlohmann::json j{{"mesh", path.string()},
                           {"out", *out},
                           {"segments", r.count},
                           {"area_percent", percent},
                           {"like_threshold", like.maxDissimilarity},
                           {"like", likeJson},
                           {"up", {r.up.x(), r.up.y(), r.up.z()}},
                           {"filled_faces", r.filledFaces},
                           {"seconds", seconds}};
    printJson(j.dump(2));
    return 0;
  }
  const auto withLikes = std::count_if(similar.begin(), similar.end(), [](const auto& v) { return !v.empty(); });
  std::printf("%s: %d segments (up %.3f %.3f %.3f), %td with segments like them, in %.2f s; wrote %s\n",
              path.string().c_str(), r.count, r.up.x(), r.up.y(), r.up.z(), withLikes, seconds, out->c_str());
  if (r.filledFaces > 0)
    std::fprintf(stderr,
                 "warning: %d faces had no descriptor value (no SDF hit, unreachable) and took their "
                 "neighbours'\n",
                 r.filledFaces);
  return 0;
}

// The options of the method, in the order of its stages, as every co-segmentation command's usage line names them
// (test_cli_mesh checks that a usage line names every option its command takes).
constexpr const char* kMethodUsage =
    "[--seed N] [--initial-only] [--cache DIR | --no-cache] [--descriptors thesis|intrinsic|mixed] "
    "[--upright pca|stability|y] [--axis-angle] [--orientation per-shape|coaligned [--snap-up]] [--bandwidth F] "
    "[--min-segment-area F] [--segment-features thesis|supervised|both] [--balance-terms] [--merge-opposite-sides] "
    "[--segment-context] [--position-features] [--sigma-scale F] [--sigma-neighbour K] [--local-scaling K] "
    "[--diffusion-dims N] [--diffusion-time T] [--clustering linkage|kmeans|ward|spectral|matches|subspace] "
    "[--min-cluster-fraction F] [--min-cluster-coverage F] [--synchronize-labels] [--map-affinity] [--map-samples N] "
    "[--map-seed N] [--map-draw random|even] "
    "[--data-term gaussian|self-trained] [--gaussian-components K] [--rich-model-dims K] [--shape-adapted-models] "
    "[--data-weight W] "
    "[--smoothness-weight W] [--convex-scale F] "
    "[--refine-rounds N] [--refine-segments] [--ensemble N [--ensemble-mode vote|medoid]] [--bagging N] [--overcluster "
    "F]";

PARTSCOPE_CLI_COMMAND("coseg",
                      std::string("coseg DIR --labels L|A-B --out OUTDIR [--guided [--guidance propagate|nearest]] ") +
                          kMethodUsage,
                      "Co-segmentation of a folder of shapes into L part classes (thesis ch. 4); --guided: the shapes "
                      "with a label file are examples, and their labels are carried to the others",
                      withMethodSwitches({"guided"}), runCoseg);
PARTSCOPE_CLI_COMMAND(
    "segments",
    "segments MESH --out FILE [--bandwidth F] [--min-area PERCENT] [--max-segments N] [--upright pca|stability|y] "
    "[--seed N] [--split N ...] [--like-threshold F] [--json] | DIR --out OUTDIR [...]",
    "Candidate segments of one shape, as the app's Segments tool finds them (the per-object segmentation of the "
    "co-segmentation, stages 1-2, on this shape alone: mean-shift over the diffused face descriptors, segments split "
    "by connectivity, those under PERCENT of the area merged), written as a label file with one label per segment; "
    "--split N splits segment N into finer pieces, as the tool's Shift+click (repeatable, in order); --json also "
    "lists per segment the segments like it (eq. 4.3 <= F), those the tool's Ctrl+click labels with it; "
    "for a folder, every mesh to OUTDIR/NAME.json (a mesh that fails is named and skipped)",
    {"json"}, runSegments);
PARTSCOPE_CLI_COMMAND("eval coseg",
                      std::string("eval coseg DIR --labels L [--json] [--set-sizes [--csv FILE] [--svg FILE] "
                                  "[--png FILE]] [--segments-csv FILE] [--oracle-stage3] ") +
                          kMethodUsage,
                      "Co-segment a labelled folder and report the labeling accuracy of eq. 4.12 (initial and refined)",
                      withMethodSwitches({"json", "set-sizes", "oracle-stage3"}), runEvalCoseg);
PARTSCOPE_CLI_COMMAND("eval guided",
                      std::string("eval guided CLASSDIR [--examples K] [--runs R] [--guidance propagate|nearest] "
                                  "[--baseline none|supervised] [--json] [--labels L] ") +
                          kMethodUsage,
                      "Co-segmentation guided by K labelled shapes of a labelled folder: eq. 4.12 on the others, "
                      "optionally against the supervised method trained on the same K shapes",
                      withMethodSwitches({"json"}), runEvalGuided);

}  // namespace
}  // namespace partscope::cli
