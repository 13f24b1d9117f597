// partscope-cli train / label / correspond / eval supervised (thesis chapter 3).
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <memory>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>

#include "cli.h"
#include "eval/correspondence_accuracy.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/supervised/correspond.h"
#include "methods/supervised/supervised.h"
#include "methods/supervised/supervised_eval.h"
#include "methods/supervised/train_folders.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Descriptor cache: --cache DIR, else $PARTSCOPE_CACHE, else $XDG_CACHE_HOME or ~/.cache
// /partscope/descriptors; --no-cache disables it.
fs::path cacheDir(const Args& args) {
  if (args.flag("no-cache")) return {};
  if (auto c = args.value("cache")) return *c;
  if (const char* e = std::getenv("PARTSCOPE_CACHE")) return fs::path(e) / "descriptors";
  if (const char* x = std::getenv("XDG_CACHE_HOME")) return fs::path(x) / "partscope/descriptors";
  if (const char* h = std::getenv("HOME")) return fs::path(h) / ".cache/partscope/descriptors";
  return {};
}

// Progress on stderr: one line rewritten in place on a terminal; in a log (a pipe or a file) one line
// per new stage or per 10% more, so a log does not fill with carriage returns.
RunControl progress(bool quiet) {
  if (quiet) return {};
  if (isatty(fileno(stderr)))
    return RunControl(
        [](double f, std::string_view stage) {
          std::fprintf(stderr, "\r%5.1f%% %-40.*s", 100.0 * f, static_cast<int>(stage.size()), stage.data());
        },
        nullptr, std::chrono::milliseconds(500));
  struct Last {
    std::string stage;
    double fraction = -1.0;
  };
  auto last = std::make_shared<Last>();
  return RunControl(
      [last](double f, std::string_view stage) {
        if (stage == last->stage && f < last->fraction + 0.1) return;
        last->stage = std::string(stage);
        last->fraction = f;
        std::fprintf(stderr, "%5.1f%% %.*s\n", 100.0 * f, static_cast<int>(stage.size()), stage.data());
      },
      nullptr, std::chrono::milliseconds(500));
}
void endProgress(bool quiet) {
  if (!quiet && isatty(fileno(stderr))) std::fprintf(stderr, "\r%60s\r", "");
}

// --theta-grid / --length-grid / --eta-grid: the level-1 values of the grid search as a comma-
// separated list of numbers >= 0 (level 2 refines around the best, see GridSearchOptions).
GridSearchOptions gridOptions(const Args& args) {
  GridSearchOptions g;
  const std::pair<const char*, std::vector<double>*> lists[] = {
      {"theta-grid", &g.thetaGrid}, {"length-grid", &g.lengthGrid}, {"eta-grid", &g.etaGrid}};
  for (const auto& [name, grid] : lists) {
    if (!args.value(name)) continue;
    *grid = args.doubleList(name);
    for (double x : *grid)
      if (!(x >= 0) || !std::isfinite(x))
        throw UsageError(std::string("--") + name + " expects comma-separated numbers >= 0, got '" + *args.value(name) +
                         "'");
  }
  return g;
}

// ------------------------------------------------------------------------------------- train
int runTrain(const Args& args) {
  args.rejectUnknown({"out", "seed", "cache", "no-cache", "no-grid-search", "quiet", "rounds", "faces-per-shape",
                      "theta-grid", "length-grid", "eta-grid", "spin-images", "no-label-context"});
  FolderTrainingOptions fo;
  fo.grid = gridOptions(args);
  if (args.positional().empty()) throw UsageError("expected at least one SHAPEDIR");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out MODEL is required");
  const bool quiet = args.flag("quiet");
  SupervisedTrainOptions& o = fo.train;
  o.seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  o.descriptors.cacheDir = cacheDir(args);
  o.labelBoost.rounds = args.int32Value("rounds", o.labelBoost.rounds);
  o.maxFacesPerShape = args.int32Value("faces-per-shape", o.maxFacesPerShape);
  o.descriptors.spinImages = args.flag("spin-images");
  o.labelContext = !args.flag("no-label-context");
  fo.gridSearch = !args.flag("no-grid-search");
  std::vector<fs::path> folders;
  std::vector<std::string> inputs;  // the meshes and label files trained on: the model may not replace one
  for (const auto& dir : args.positional()) {
    folders.emplace_back(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;  // trainFromFolders names it
    for (const fs::path& m : listMeshFiles(dir)) {
      inputs.push_back(m.string());
      if (const auto l = findLabelFile(m)) inputs.push_back(l->string());
    }
  }
  rejectOutputOverInputs("--out", *out, inputs);
  const FolderTrainingResult r = trainFromFolders(folders, fo, progress(quiet));
  endProgress(quiet);
  for (const auto& s : r.skipped) std::fprintf(stderr, "skipped %s\n", s.c_str());
  if (r.grid) {
    const GridSearchResult& g = *r.grid;
    // w_eta is searched on joint labelings of validation pairs only; say so instead of "joint 0%".
    char joint[96];
    if (r.gridShapes >= 2 && !r.trained.model.pairClassifier.stumps.empty())
      std::snprintf(joint, sizeof joint, "joint %.1f%%", 100 * g.bestJointAccuracy);
    else
      std::snprintf(joint, sizeof joint, "w_eta not searched: fewer than 2 grid-search shapes");
    std::printf("grid search on %d shapes: w_theta %.4g, w_l %.4g, w_eta %.4g (labeling %.1f%%, %s, %d evaluations)\n",
                r.gridShapes, g.best.theta, g.best.length, g.best.eta, 100 * g.bestLabelingAccuracy, joint,
                g.evaluations);
  }
  writeSupervisedModel(*out, r.trained.model);
  for (const auto& w : r.trained.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("trained on %d shape%s (%d learn, %d grid search), %zu labels, %d sampled faces, %d pair samples\n",
              r.shapes, r.shapes == 1 ? "" : "s", r.learnShapes, r.gridShapes, r.trained.model.labels.size(),
              r.trained.sampledFaces, r.trained.pairSamples);
  const TrainStageSeconds& t = r.trained.seconds;
  std::printf(
      "seconds: descriptors %.2f, label classifiers %.2f, label context %.2f, pair classifier %.2f, compatibility "
      "%.2f, "
      "grid search %.2f, total %.2f\n",
      r.descriptorSeconds, t.labelClassifiers, t.labelContext, t.pairClassifier, t.compatibility, r.gridSeconds,
      r.totalSeconds);
  std::printf("descriptor blocks (s, summed over shapes; 0 = cached):");
  for (int b = 0; b < kNumDescriptorBlocks; ++b)
    if (r.blockSize[b] > 0) std::printf(" %s %.2f", descriptorBlockName(DescriptorBlock(b)), r.blockSeconds[b]);
  std::printf("\nmodel written to %s\n", out->c_str());
  return 0;
}

// ------------------------------------------------------------------------------------- label
void writeProbabilities(const fs::path& path, const SupervisedModel& m, const Eigen::MatrixXd& p) {
  writeFileAtomically(path, [&](std::ostream& os) {
    os << "# p(label | descriptors) per face (thesis 3.3); columns:";
    for (const auto& n : m.labels) os << ' ' << n;
    os << '\n';
    char buf[32];
    for (Eigen::Index f = 0; f < p.rows(); ++f) {
      for (Eigen::Index l = 0; l < p.cols(); ++l) {
        std::snprintf(buf, sizeof buf, l ? " %.6g" : "%.6g", p(f, l));
        os << buf;
      }
      os << '\n';
    }
  });
}

// Compares with a ground-truth file by label name; labels the model lacks are reported.
void reportTruth(const SupervisedModel& m, const Mesh& mesh, const std::vector<int>& labels,
                 const fs::path& truthPath) {
  const Labeling t = readLabels(truthPath, mesh);
  const std::vector<int> truth = labelsInModelIds(m, t);
  for (const auto& n : t.names)
    if (std::find(m.labels.begin(), m.labels.end(), n) == m.labels.end())
      std::fprintf(stderr,
                   "warning: ground-truth label '%s' is not in the model's vocabulary; its faces count as wrong\n",
                   n.c_str());
  std::printf("labeling accuracy (eq. 4.12) against %s: %.2f%%\n", truthPath.string().c_str(),
              100.0 * supervisedLabelingAccuracy(mesh, labels, truth));
}

// label MODEL DIR --out OUTDIR (core labelFolder): one OUTDIR/<name>.json per mesh, each scored
// against a label file beside it; a mesh that fails is reported and the others go on.
int runLabelFolder(const SupervisedModel& model, const fs::path& dir, const fs::path& outDir, const Args& args) {
  const FolderLabelingResult r = labelFolder(model, dir, outDir, cacheDir(args), progress(args.flag("quiet")));
  endProgress(args.flag("quiet"));
  for (const auto& s : r.shapes) {
    if (s.status != "ok") {
      std::fprintf(stderr, "%s %s\n", s.meshPath.string().c_str(), s.status.c_str());
      continue;
    }
    std::printf("%s: %d faces -> %s", s.meshPath.filename().string().c_str(), s.faces, s.output.string().c_str());
    if (s.accuracy)
      std::printf(" (accuracy %.1f%% against %s)", 100.0 * *s.accuracy, s.truthPath->filename().string().c_str());
    std::printf("\n");
    if (!s.truthProblem.empty()) std::fprintf(stderr, "warning: not scored: %s\n", s.truthProblem.c_str());
  }
  std::printf("labelled %d of %zu meshes in %.1f s", r.labelled, r.shapes.size(), r.seconds);
  if (r.scored > 0)
    std::printf("; mean accuracy %.1f%% over the %d with a label file", 100.0 * r.meanAccuracy, r.scored);
  std::printf("\n");
  if (r.labelled == 0) throw InvalidInput("no mesh of " + dir.string() + " could be labelled");
  return 0;
}

int runLabel(const Args& args) {
  args.rejectUnknown({"out", "probabilities", "cache", "no-cache", "truth", "quiet"});
  const SupervisedModel model = readSupervisedModel(args.positional(0, "MODEL"));
  const fs::path meshPath = args.positional(1, "MESH");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out LABELS is required");
  if (fs::is_directory(meshPath)) {
    if (args.value("probabilities") || args.value("truth"))
      throw UsageError(
          "--probabilities and --truth are for one mesh; a folder is scored against the label files in it");
    return runLabelFolder(model, meshPath, *out, args);
  }
  // Outputs must not replace the inputs (with --out = --truth the labels were scored against
  // themselves: 100%).
  std::vector<std::string> inputs{meshPath.string(), args.positional(0, "MODEL")};
  if (const auto t = args.value("truth")) inputs.push_back(*t);
  rejectOutputOverInputs("--out", *out, inputs);
  if (const auto p = args.value("probabilities")) rejectOutputOverInputs("--probabilities", *p, inputs);
  const Mesh mesh = readMesh(meshPath);
  const auto t0 = Clock::now();
  const MeshLabeling r = labelMeshWithModel(model, mesh, cacheDir(args), progress(args.flag("quiet")));
  endProgress(args.flag("quiet"));
  writeLabels(*out, mesh, modelLabeling(model, r.labels));
  if (auto pf = args.value("probabilities")) writeProbabilities(*pf, model, r.probabilities);
  std::printf("%s: %d faces labelled in %.2f s (descriptors %s) -> %s\n", meshPath.string().c_str(), mesh.numFaces(),
              since(t0), r.descriptorsFromCache ? "cached" : "computed", out->c_str());
  if (auto t = args.value("truth")) reportTruth(model, mesh, r.labels, *t);
  return 0;
}

// -------------------------------------------------------------------------------- correspond
// Joint labeling of two shapes (core correspondShapes): both label files and correspondence.json.
int runCorrespond(const Args& args) {
  args.rejectUnknown({"out", "no-content", "cache", "no-cache", "json", "quiet", "seed"});
  const SupervisedModel model = readSupervisedModel(args.positional(0, "MODEL"));
  const fs::path pa = args.positional(1, "MESH_A"), pb = args.positional(2, "MESH_B");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out OUTDIR is required");
  const bool content = !args.flag("no-content");
  if (content && model.pairClassifier.stumps.empty())
    throw InvalidInput("correspond: the model has no pair classifier; use --no-content");
  const Mesh a = readMesh(pa), b = readMesh(pb);
  const bool quiet = args.flag("quiet") || args.flag("json");
  const RunControl rc = progress(quiet);
  CorrespondOptions co;
  co.content = content;
  co.seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  co.descriptorCache = cacheDir(args);
  const CorrespondenceResult cr = correspondShapes(model, a, b, co, rc);
  const JointLabelingResult& j = cr.joint;
  const double tDesc = cr.descriptorSeconds, tJoint = cr.jointSeconds;
  endProgress(quiet);
  fs::create_directories(*out);
  // <stem>_labels.json per mesh; two meshes with the same stem get _a / _b so neither is lost.
  const bool same = pa.stem() == pb.stem();
  const fs::path la = fs::path(*out) / (pa.stem().string() + (same ? "_a" : "") + "_labels.json");
  const fs::path lb = fs::path(*out) / (pb.stem().string() + (same ? "_b" : "") + "_labels.json");
  writeLabels(la, a, modelLabeling(model, j.labelsA));
  writeLabels(lb, b, modelLabeling(model, j.labelsB));
  nlohmann::json rep;
  rep["mesh_a"] = pa.string();
  rep["mesh_b"] = pb.string();
  rep["labels_a"] = la.string();
  rep["labels_b"] = lb.string();
  rep["inter_mesh_arcs"] = j.arcs.size();
  rep["content"] = content;
  rep["weights"] = {{"theta", model.weights.theta}, {"length", model.weights.length}, {"eta", model.weights.eta}};
  rep["seconds"] = {{"descriptors", tDesc}, {"pairing_and_joint_labeling", tJoint}};
  // Which labels match (present on both), with area fractions and segment counts.
  rep["parts"] = nlohmann::json::array();
  for (const CorrespondedPart& p : cr.parts)
    rep["parts"].push_back({{"label", model.labels[static_cast<std::size_t>(p.label)]},
                            {"matched", p.matched()},
                            {"area_a", p.areaA},
                            {"area_b", p.areaB},
                            {"segments_a", p.segmentsA},
                            {"segments_b", p.segmentsB}});
  writeTextFileAtomically(fs::path(*out) / "correspondence.json", rep.dump(2) + "\n");
  if (args.flag("json")) {
    printJson(rep.dump(2));
    return 0;
  }
  std::printf("%-20s %8s %10s %10s %6s %6s\n", "label", "matched", "area A %", "area B %", "seg A", "seg B");
  for (const auto& p : rep["parts"])
    std::printf("%s %8s %10.2f %10.2f %6d %6d\n", padRight(p["label"].get<std::string>(), 20).c_str(),
                p["matched"].get<bool>() ? "yes" : "no", 100 * p["area_a"].get<double>(),
                100 * p["area_b"].get<double>(), p["segments_a"].get<int>(), p["segments_b"].get<int>());
  std::printf("%zu inter-mesh arcs; descriptors %.2f s, pairing + joint labeling %.2f s; written to %s\n",
              j.arcs.size(), tDesc, tJoint, out->c_str());
  return 0;
}

// ---------------------------------------------------------------------------- eval supervised
int runEval(const Args& args) {
  args.rejectUnknown({"runs", "seed", "json", "cache", "no-cache", "fixed-weights", "max-pairs", "quiet", "rounds",
                      "faces-per-shape", "theta-grid", "length-grid", "eta-grid", "spin-images", "no-label-context"});
  const fs::path dir = args.positional(0, "CLASSDIR");
  SupervisedEvalOptions o;
  o.runs = args.int32Value("runs", 5);
  o.seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  o.gridSearch = !args.flag("fixed-weights");
  o.maxTestPairs = args.int32Value("max-pairs", 0);
  o.train.labelBoost.rounds = args.int32Value("rounds", o.train.labelBoost.rounds);
  o.train.maxFacesPerShape = args.int32Value("faces-per-shape", o.train.maxFacesPerShape);
  o.train.descriptors.cacheDir = cacheDir(args);
  o.train.descriptors.spinImages = args.flag("spin-images");
  o.train.labelContext = !args.flag("no-label-context");
  o.grid = gridOptions(args);
  const bool json = args.flag("json");
  const ShapeSet set = loadShapeSet(dir);
  for (const auto& e : set.shapes)
    if (!e.loaded) std::fprintf(stderr, "skipped %s: %s\n", e.meshPath.string().c_str(), e.error.c_str());
  const SupervisedEvalResult r = evaluateSupervised(set, o, progress(json || args.flag("quiet")));
  endProgress(json || args.flag("quiet"));
  if (json) {
    nlohmann::json j;
    j["class"] = dir.filename().string().empty() ? dir.parent_path().filename().string() : dir.filename().string();
    j["correspondence_mean"] = 100 * r.correspondenceMean;
    j["labeling_mean"] = 100 * r.labelingMean;
    j["knowledge_only_correspondence_mean"] = 100 * r.knowledgeOnlyCorrespondenceMean;
    j["knowledge_only_labeling_mean"] = 100 * r.knowledgeOnlyLabelingMean;
    j["grid_search"] = o.gridSearch;
    // The classifier capacity actually used, so that JSON files of different settings can be told apart.
    j["rounds"] = o.train.labelBoost.rounds;
    j["faces_per_shape"] = o.train.maxFacesPerShape;
    j["spin_images"] = o.train.descriptors.spinImages;
    j["label_context"] = o.train.labelContext;
    j["seconds"] = r.seconds;
    j["descriptor_seconds"] = r.descriptorSeconds;
    j["skipped"] = r.skipped;
    j["runs"] = nlohmann::json::array();
    for (const auto& run : r.runs) {
      nlohmann::json jr;
      jr["train"] = run.trainShapes;
      jr["validation"] = run.validationShapes;
      jr["test"] = run.testShapes;
      jr["weights"] = {{"theta", run.weights.theta}, {"length", run.weights.length}, {"eta", run.weights.eta}};
      jr["correspondence_mean"] = 100 * run.correspondenceMean;
      jr["labeling_mean"] = 100 * run.labelingMean;
      jr["knowledge_only_correspondence_mean"] = 100 * run.knowledgeOnlyCorrespondenceMean;
      jr["knowledge_only_labeling_mean"] = 100 * run.knowledgeOnlyLabelingMean;
      jr["pairs"] = run.pairs.size();
      jr["warnings"] = run.warnings;
      jr["seconds"] = {{"train", run.trainSeconds}, {"grid_search", run.gridSeconds}, {"test", run.testSeconds}};
      j["runs"].push_back(jr);
    }
    printJson(j.dump(2));
    return 0;
  }
  for (const auto& s : r.skipped) std::printf("skipped %s\n", s.c_str());
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const auto& run = r.runs[i];
    std::printf(
        "run %zu: %zu learn / %zu grid / %zu test, %zu pairs, w = (%.3g, %.3g, %.3g): correspondence %.1f%% "
        "(knowledge only %.1f%%), labeling %.1f%% (knowledge only %.1f%%) [train %.1f s, grid %.1f s, test %.1f s]\n",
        i + 1, run.trainShapes.size(), run.validationShapes.size(), run.testShapes.size(), run.pairs.size(),
        run.weights.theta, run.weights.length, run.weights.eta, 100 * run.correspondenceMean,
        100 * run.knowledgeOnlyCorrespondenceMean, 100 * run.labelingMean, 100 * run.knowledgeOnlyLabelingMean,
        run.trainSeconds, run.gridSeconds, run.testSeconds);
    for (const auto& w : run.warnings) std::printf("  warning: %s\n", w.c_str());
  }
  std::printf(
      "mean over %zu runs: correspondence %.1f%% (knowledge only %.1f%%), labeling %.1f%% (knowledge only %.1f%%); "
      "%.1f s\n",
      r.runs.size(), 100 * r.correspondenceMean, 100 * r.knowledgeOnlyCorrespondenceMean, 100 * r.labelingMean,
      100 * r.knowledgeOnlyLabelingMean, r.seconds);
  return 0;
}

}  // namespace

// --rounds: stumps per label classifier (default 150); --faces-per-shape: training faces sampled
// per shape (default 1500). Lower values train faster at some cost in accuracy. --theta-grid etc.:
// level-1 values of the grid search (default 0,0.03,0.1,0.3,1,3; eta 0,0.1,0.3,1,3).
// --spin-images: add the spin-image descriptor block (FaceDescriptorOptions::spinImages, 25 more
// columns, off by default); the model records it, so label/correspond use it without the flag.
// --no-label-context: without the second classifier stage that sees the out-of-fold label
// probabilities of each face's surroundings (auto-context, label_context.h; on by default).
PARTSCOPE_CLI_COMMAND("train",
                      "train SHAPEDIR... --out MODEL [--seed N] [--cache DIR|--no-cache] [--no-grid-search] "
                      "[--rounds N] [--faces-per-shape N] [--spin-images] [--no-label-context] [--theta-grid LIST] "
                      "[--length-grid LIST] [--eta-grid LIST] "
                      "[--quiet]",
                      "Learn per-label classifiers, pair classifier and label compatibility from labelled shapes.",
                      {"no-cache", "no-grid-search", "quiet", "spin-images", "no-label-context"}, runTrain);
PARTSCOPE_CLI_COMMAND(
    "label",
    "label MODEL MESH --out LABELS [--probabilities FILE] [--truth LABELS] [--cache DIR|--no-cache] [--quiet] | "
    "label MODEL DIR --out OUTDIR",
    "Label one mesh (or every mesh of a folder, OUTDIR/<name>.json each) with a trained model (probabilistic labels "
    "+ graph cut).",
    {"no-cache", "quiet"}, runLabel);
PARTSCOPE_CLI_COMMAND(
    "correspond",
    "correspond MODEL MESH_A MESH_B --out OUTDIR [--no-content] [--json] [--seed N] [--cache DIR|--no-cache] "
    "[--quiet]",
    "Part correspondence by joint labeling of two meshes (labels for both + matched parts).",
    {"no-content", "no-cache", "json", "quiet"}, runCorrespond);
// --max-pairs: only the first N test pairs per run (default 0 = all); --rounds, --faces-per-shape,
// --spin-images, --no-label-context and the grids as for train.
PARTSCOPE_CLI_COMMAND(
    "eval supervised",
    "eval supervised CLASSDIR [--runs 5] [--seed N] [--json] [--fixed-weights] "
    "[--cache DIR|--no-cache] [--rounds N] [--faces-per-shape N] [--spin-images] [--no-label-context] "
    "[--max-pairs N] "
    "[--theta-grid LIST] [--length-grid LIST] [--eta-grid LIST] [--quiet]",
    "Thesis 3.5 protocol: 60/40 splits, joint labeling of test pairs, eq. 3.5 and 4.12 accuracies.",
    {"json", "no-cache", "fixed-weights", "quiet", "spin-images", "no-label-context"}, runEval);

}  // namespace partscope::cli
