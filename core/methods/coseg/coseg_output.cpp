#include "methods/coseg/coseg_output.h"

#include <chrono>
#include <map>

#include "eval/segmentation_metrics.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {
namespace fs = std::filesystem;

std::vector<CosegInputShape> cosegInputs(const ShapeSet& set, bool examples) {
  std::vector<CosegInputShape> in;
  for (const auto& e : set.shapes) {
    in.push_back({e.name, e.loaded ? &e.mesh : nullptr, e.error});
    if (examples && e.loaded && e.labels) in.back().exampleLabels = &e.labels->faceLabels;
  }
  return in;
}

void setGuidedLabels(CosegOptions& o, const ShapeSet& set, const fs::path& dir) {
  if (set.vocabulary.empty())
    throw InvalidInput("guided co-segmentation needs at least one labelled shape in " + dir.string() +
                       " (a label file next to its mesh, e.g. <name>.json or <name>.seg)");
  const int V = static_cast<int>(set.vocabulary.size());
  if (o.numLabels == 0) o.numLabels = V;
  if (o.numLabels < V)
    throw InvalidInput("L = " + std::to_string(o.numLabels) + " is fewer than the " + std::to_string(V) +
                       " labels of the example shapes in " + dir.string());
  o.labelNames = set.vocabulary;
  for (int k = V; k < o.numLabels; ++k) o.labelNames.push_back("part" + std::to_string(k));
}

std::vector<const Mesh*> cosegMeshes(const ShapeSet& set) {
  std::vector<const Mesh*> meshes;
  for (const auto& e : set.shapes) meshes.push_back(e.loaded ? &e.mesh : nullptr);
  return meshes;
}

double segmentOracleAccuracy(const Mesh& mesh, const std::vector<int>& segments, const std::vector<int>& truth) {
  std::map<std::pair<int, int>, double> area;  // (segment, truth label) -> area
  const Eigen::VectorXd& a = mesh.faceAreas();
  double total = 0.0;
  for (std::size_t f = 0; f < segments.size() && f < truth.size(); ++f) {
    if (truth[f] < 0) continue;
    area[{segments[f], truth[f]}] += a[static_cast<Eigen::Index>(f)];
    total += a[static_cast<Eigen::Index>(f)];
  }
  std::map<int, double> best;
  for (const auto& [key, v] : area) best[key.first] = std::max(best[key.first], v);
  double good = 0.0;
  for (const auto& [seg, v] : best) good += v;
  return total > 0.0 ? good / total : 0.0;
}

CosegEvaluation evaluateCoseg(const ShapeSet& set, const std::vector<std::size_t>& idx, const CosegResult& r) {
  if (idx.size() != r.shapes.size())
    throw InvalidInput("evaluateCoseg: " + std::to_string(idx.size()) + " set indices for " +
                       std::to_string(r.shapes.size()) + " co-segmented shapes");
  CosegEvaluation ev;
  std::vector<LabeledShapeView> vi, vr;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const CosegShapeResult& s = r.shapes[k];
    if (idx[k] >= set.shapes.size()) throw InvalidInput("evaluateCoseg: set index out of range");
    const ShapeEntry& e = set.shapes[idx[k]];
    if (!s.used || !e.labels) continue;
    vi.push_back({&e.mesh.faceAreas(), &s.initialLabels, &e.labels->faceLabels});
    vr.push_back({&e.mesh.faceAreas(), &s.refinedLabels, &e.labels->faceLabels});
    ev.evaluated.push_back(k);
    ev.segmentOracle.push_back(segmentOracleAccuracy(e.mesh, s.segments, e.labels->faceLabels));
    ev.segmentOracleMean += ev.segmentOracle.back();
  }
  if (!ev.segmentOracle.empty()) ev.segmentOracleMean /= static_cast<double>(ev.segmentOracle.size());
  const int T = static_cast<int>(set.vocabulary.size());
  ev.initial = setLabelingAccuracy(vi, r.numLabels, T);
  ev.refined = setLabelingAccuracy(vr, r.numLabels, T);
  if (T == 0) return ev;
  for (std::size_t k = 0; k < vi.size(); ++k) {
    ev.initialIou.push_back(meanPartIou(*vi[k].faceAreas, *vi[k].found, *vi[k].truth, T, ev.initial.foundToTruth));
    ev.refinedIou.push_back(meanPartIou(*vr[k].faceAreas, *vr[k].found, *vr[k].truth, T, ev.refined.foundToTruth));
    ev.initialIouMean += ev.initialIou.back() / static_cast<double>(vi.size());
    ev.refinedIouMean += ev.refinedIou.back() / static_cast<double>(vi.size());
  }
  return ev;
}

Labeling cosegLabeling(const std::vector<int>& faceLabels, int numLabels, const std::vector<std::string>& names) {
  Labeling l;
  const bool named = static_cast<int>(names.size()) >= numLabels;
  for (int k = 0; k < numLabels; ++k) l.labelId(named ? names[k] : "part" + std::to_string(k));
  l.faceLabels = faceLabels;
  return l;
}

nlohmann::json cosegResultJson(const CosegResult& r, const CosegOptions& o) {
  nlohmann::json j;
  j["labels_requested"] = o.numLabels;
  j["labels"] = r.numLabels;
  j["seed"] = o.seed;
  j["refined"] = o.refine;
  j["segments"] = r.numSegments;
  j["sigma"] = r.sigma;
  j["model_log_likelihood"] = r.modelLogLikelihood;
  j["dissimilarity_term_medians"] = r.dissimilarityTermMedians;  // EMD of the 3 histograms, area, geometry
  if (o.synchronizeLabels)
    j["label_sync"] = {{"agreement_before", r.syncAgreementBefore},
                       {"agreement_after", r.syncAgreementAfter},
                       {"sweeps", r.syncSweeps}};
  if (o.mapAffinity)
    j["map_affinity"] = {{"scale", r.mapAffinityScale},
                         {"mean_coverage", r.mapCoverage},
                         {"left_out", r.mapFailures},
                         {"from_cache", r.mapsFromCache}};
  if (o.shapeAdaptedModels) j["shape_adaptation"] = r.shapeAdaptation;  // per class, the mean alpha
  if (o.ensembleRuns > 1) {
    j["ensemble_agreement"] = r.ensembleAgreement;
    j["ensemble_seed"] = r.ensembleSeed;  // the run returned (the reference when voting)
  }
  j["eigenvalues"] = std::vector<double>(r.eigenvalues.data(), r.eigenvalues.data() + r.eigenvalues.size());
  j["disconnected_affinity"] = r.disconnectedAffinity;
  j["cluster_sizes"] = r.clusterSizes;
  j["cluster_shapes"] = r.clusterShapes;
  j["cluster_priors"] = r.clusterPriors;
  j["notes"] = r.notes;
  j["guided"] = r.guided;
  if (r.guided) {
    j["guidance"] = o.guidance == CosegOptions::Guidance::Nearest ? "nearest" : "propagate";
    j["label_names"] = o.labelNames;
  }
  j["coalign_reference"] = r.coalignReference >= 0
                               ? nlohmann::json(r.shapes[static_cast<std::size_t>(r.coalignReference)].name)
                               : nlohmann::json();
  nlohmann::json t = nlohmann::json::object();
  double total = 0.0;
  for (const auto& s : r.timings) {
    t[s.stage] = s.seconds;
    total += s.seconds;
  }
  t["total"] = total;
  j["timings"] = t;
  const char* features = o.segmentFeatures == CosegOptions::SegmentFeatures::Supervised ? "supervised"
                         : o.segmentFeatures == CosegOptions::SegmentFeatures::Both     ? "both"
                                                                                        : "thesis";
  j["options"] = {{"mean_shift_bandwidth", o.meanShiftBandwidth},
                  {"segmentation_diffusion_time", o.segmentationDiffusionTime},
                  {"min_segment_area", o.minSegmentArea},
                  {"histogram_bins", o.histogramBins},
                  {"diffusion_time", o.diffusion.time},
                  {"sigma_scale", o.diffusion.sigmaScale},
                  {"min_cluster_fraction", o.minClusterFraction},
                  {"min_cluster_coverage", o.minClusterCoverage},
                  {"segment_features", features},
                  {"sigma_neighbour", o.diffusion.sigmaNeighbour},
                  {"diffusion_dimensions", o.diffusion.dimensions},
                  {"local_scaling", o.diffusion.localScalingNeighbour},
                  {"data_weight", o.dataWeight},
                  {"smoothness_weight", o.smoothnessWeight},
                  {"refine_rounds", o.refineRounds},
                  {"refine_unit", o.refineUnit == CosegOptions::RefineUnit::Segments ? "segments" : "faces"},
                  {"gaussian_components", o.gaussian.components},
                  {"ensemble_runs", o.ensembleRuns},
                  {"ensemble_mode", o.ensembleMode == CosegOptions::EnsembleMode::Medoid ? "medoid" : "vote"},
                  {"bagging_rounds", o.baggingRounds},
                  {"overcluster_factor", o.overclusterFactor},
                  {"data_term", o.dataTerm == CosegOptions::DataTerm::SelfTrained ? "self-trained" : "gaussian"},
                  {"self_train_folds", o.selfTrainFolds},
                  {"balance_terms", o.balanceDissimilarityTerms},
                  {"axis_angle", o.descriptors.normalAxisAngle},
                  {"merge_opposite_sides", o.mergeOppositeSides},
                  {"segment_context", o.segmentContext},
                  {"synchronize_labels", o.synchronizeLabels},
                  {"map_affinity", o.mapAffinity},
                  {"map_samples", o.mapSamples},
                  {"map_seed", o.mapSeed},
                  {"map_draw", o.mapDraw == CosegOptions::MapDraw::Even ? "even" : "random"},
                  {"shape_adapted_models", o.shapeAdaptedModels},
                  {"position_features", o.positionFeatures},
                  {"rich_model_dims", o.richModelDimensions},
                  {"example_segments_only", o.exampleSegmentsOnly},
                  {"sdf_rays", o.descriptors.sdf.raysPerFace},
                  {"upright", static_cast<int>(o.descriptors.upright.method)},
                  {"orientation", o.coalignSet ? "coaligned" : "per-shape"},
                  {"snap_up", o.snapUpToFileAxes},
                  {"clustering", o.clustering == CosegOptions::Clustering::KMeans     ? "kmeans"
                                 : o.clustering == CosegOptions::Clustering::Ward     ? "ward"
                                 : o.clustering == CosegOptions::Clustering::Spectral ? "spectral"
                                 : o.clustering == CosegOptions::Clustering::Matches  ? "matches"
                                 : o.clustering == CosegOptions::Clustering::Subspace ? "subspace"
                                                                                      : "linkage"},
                  {"descriptors", o.descriptors.set == CosegDescriptorSet::Intrinsic ? "intrinsic"
                                  : o.descriptors.set == CosegDescriptorSet::Mixed   ? "mixed"
                                                                                     : "thesis"},
                  {"cache", o.cacheFolder.string()}};
  return j;
}

nlohmann::json cosegShapeJson(const CosegShapeResult& s) {
  return {{"name", s.name},
          {"status", s.status},
          {"used", s.used},
          {"example", s.example},
          {"warnings", s.warnings},
          {"segments", s.numSegments},
          {"faces", s.segments.size()},
          {"descriptors_from_cache", s.descriptorsFromCache},
          {"up", {s.up.x(), s.up.y(), s.up.z()}},
          {"coalign_residual", s.coalignResidual}};
}

CosegOutputResult writeCosegOutput(const fs::path& outDir, const std::vector<const Mesh*>& meshes, const CosegResult& r,
                                   const CosegOptions& o, const nlohmann::json& extra) {
  if (meshes.size() != r.shapes.size())
    throw InvalidInput("writeCosegOutput: " + std::to_string(meshes.size()) + " meshes for " +
                       std::to_string(r.shapes.size()) + " shapes");
  createOutputFolder(outDir);
  CosegOutputResult out;
  out.report = outDir / "report.json";
  nlohmann::json report = cosegResultJson(r, o);
  if (extra.is_object())
    for (const auto& [key, value] : extra.items()) report[key] = value;
  report["shapes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.shapes.size(); ++i) {
    const CosegShapeResult& s = r.shapes[i];
    nlohmann::json sj = cosegShapeJson(s);
    CosegOutputShape os{s.name, s.used, s.status, {}};
    if (s.used && !meshes[i]) {
      os.status = sj["status"] = "labels not written: no mesh given";
    } else if (s.used) {
      const Mesh& mesh = *meshes[i];
      const fs::path seg = outDir / (s.name + ".seg"), js = outDir / (s.name + ".json");
      try {
        const Labeling lab = cosegLabeling(s.refinedLabels, r.numLabels, o.labelNames);
        writeLabels(seg, mesh, lab);
        os.files.push_back(seg);
        writeLabels(js, mesh, lab);
        os.files.push_back(js);
        if (o.refine) {
          const fs::path initial = outDir / (s.name + "_initial.seg");
          writeLabels(initial, mesh, cosegLabeling(s.initialLabels, r.numLabels, o.labelNames));
          os.files.push_back(initial);
        }
        sj["files"] = {seg.filename().string(), js.filename().string()};
        ++out.written;
      } catch (const std::exception& e) {
        os.status = std::string("labels not written: ") + e.what();
        sj["status"] = os.status;
      }
    }
    report["shapes"].push_back(sj);
    out.shapes.push_back(std::move(os));
  }
  writeTextFileAtomically(out.report, report.dump(2) + "\n");
  return out;
}

CosegSweepResult cosegmentLabelRange(const ShapeSet& set, CosegOptions o, int from, int to,
                                     const std::filesystem::path& outDir, const nlohmann::json& extra,
                                     const RunControl& control,
                                     const std::function<void(const CosegSweepRun&)>& onRun) {
  if (from < 1 || to < from || to - from > 15)
    throw InvalidInput("a range of L needs 1 <= first <= last <= first + 15 (got " + std::to_string(from) + "-" +
                       std::to_string(to) + ")");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::vector<CosegInputShape> inputs = cosegInputs(set, false);
  const std::vector<const Mesh*> meshes = cosegMeshes(set);
  std::vector<std::size_t> idx(set.shapes.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  CosegSweepResult out;
  nlohmann::json rows = nlohmann::json::array();
  const int n = to - from + 1;
  for (int L = from; L <= to; ++L) {
    const auto t1 = Clock::now();
    o.numLabels = L;
    const RunControl part = control.sub(static_cast<double>(L - from) / n, static_cast<double>(L - from + 1) / n);
    const CosegResult r = cosegment(inputs, o, part);
    part.throwIfCancelled();
    CosegSweepRun run;
    run.labelsRequested = L;
    run.labels = r.numLabels;
    run.segments = r.numSegments;
    for (const CosegShapeResult& s : r.shapes) run.usedShapes += s.used ? 1 : 0;
    for (int c : r.clusterShapes) run.rareClusters += 2 * c < run.usedShapes ? 1 : 0;
    run.modelLogLikelihood = r.modelLogLikelihood;
    run.clusterSizes = r.clusterSizes;
    run.clusterShapes = r.clusterShapes;
    run.folder = outDir / ("L" + std::to_string(L));
    const CosegEvaluation ev = evaluateCoseg(set, idx, r);
    run.scored = static_cast<int>(ev.evaluated.size());
    if (run.scored > 0) {
      run.initialAgreement = ev.initial.mean;
      run.refinedAgreement = ev.refined.mean;
    }
    nlohmann::json more = extra;
    more["seconds"] = std::chrono::duration<double>(Clock::now() - t1).count();
    writeCosegOutput(run.folder, meshes, r, o, more);
    run.seconds = std::chrono::duration<double>(Clock::now() - t1).count();
    nlohmann::json row{{"labels_requested", run.labelsRequested},
                       {"labels", run.labels},
                       {"segments", run.segments},
                       {"clusters_in_fewer_than_half_the_shapes", run.rareClusters},
                       {"model_log_likelihood", run.modelLogLikelihood},
                       {"cluster_sizes", run.clusterSizes},
                       {"cluster_shapes", run.clusterShapes},
                       {"seconds", run.seconds},
                       {"folder", run.folder.string()}};
    if (run.scored > 0) {
      row["scored_shapes"] = run.scored;
      row["initial_agreement"] = 100.0 * run.initialAgreement;
      row["refined_agreement"] = 100.0 * run.refinedAgreement;
    }
    rows.push_back(std::move(row));
    out.runs.push_back(run);
    if (onRun) onRun(out.runs.back());
  }
  nlohmann::json table = extra;
  table["runs"] = rows;
  table["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
  out.table = outDir / "sweep.json";
  writeTextFileAtomically(out.table, table.dump(2) + "\n");
  return out;
}

}  // namespace partscope
