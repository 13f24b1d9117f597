// Thesis 3.5 evaluation protocol.
#include "methods/supervised/supervised_eval.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "eval/correspondence_accuracy.h"
#include "util/errors.h"

namespace partscope {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
}  // namespace

SupervisedEvalResult evaluateSupervised(const ShapeSet& set, const SupervisedEvalOptions& options,
                                        const RunControl& control) {
  if (options.runs < 1 || !(options.trainFraction > 0 && options.trainFraction < 1) ||
      !(options.learnFraction > 0 && options.learnFraction <= 1) || options.maxTestPairs < 0)
    throw InvalidInput("supervised evaluation: runs >= 1, fractions in (0, 1) expected");
  const auto t0 = Clock::now();
  SupervisedEvalResult out;
  std::vector<int> usable;
  for (int i = 0; i < static_cast<int>(set.shapes.size()); ++i) {
    const ShapeEntry& e = set.shapes[i];
    if (!e.loaded)
      out.skipped.push_back(e.name + ": " + e.error);
    else if (!e.labels)
      out.skipped.push_back(e.name + ": no label file");
    else
      usable.push_back(i);
  }
  const int n = static_cast<int>(usable.size());
  if (n < 5)
    throw InvalidInput("supervised evaluation of '" + set.folder.string() + "' needs >= 5 labelled shapes, " +
                       std::to_string(n) + " loaded");
  // Descriptors once per shape (the cache makes later evaluations cheap).
  std::vector<FaceDescriptors> desc(set.shapes.size());
  const auto td = Clock::now();
  for (int k = 0; k < n; ++k)
    desc[usable[k]] = computeFaceDescriptors(set.shapes[usable[k]].mesh, options.train.descriptors,
                                             control.sub(0.4 * k / n, 0.4 * (k + 1) / n));
  out.descriptorSeconds = since(td);

  for (int run = 0; run < options.runs; ++run) {
    const RunControl rc = control.sub(0.4 + 0.6 * run / options.runs, 0.4 + 0.6 * (run + 1) / options.runs);
    SupervisedRunResult R;
    std::mt19937_64 rng(options.seed * 7919 + static_cast<std::uint64_t>(run));
    std::vector<int> perm = usable;
    std::shuffle(perm.begin(), perm.end(), rng);
    const int minTrain = options.gridSearch ? 3 : 2;
    const int nTrain = std::clamp(static_cast<int>(std::lround(options.trainFraction * n)), minTrain, n - 2);
    int nLearn = options.gridSearch ? static_cast<int>(std::lround(options.learnFraction * nTrain)) : nTrain;
    nLearn = std::clamp(nLearn, 2, options.gridSearch ? nTrain - 1 : nTrain);
    std::vector<int> learn(perm.begin(), perm.begin() + nLearn), valid(perm.begin() + nLearn, perm.begin() + nTrain),
        test(perm.begin() + nTrain, perm.end());
    for (int i : learn) R.trainShapes.push_back(set.shapes[i].name);
    for (int i : valid) R.validationShapes.push_back(set.shapes[i].name);
    for (int i : test) R.testShapes.push_back(set.shapes[i].name);

    auto tt = Clock::now();
    std::vector<TrainingShape> ts;
    std::vector<FaceDescriptors> td2;
    for (int i : learn) {
      ts.push_back({set.shapes[i].name, &set.shapes[i].mesh, &*set.shapes[i].labels});
      td2.push_back(desc[i]);
    }
    SupervisedTrainOptions to = options.train;
    to.seed = options.train.seed + 104729ull * run;
    SupervisedTrainResult tr = trainSupervised(ts, set.vocabulary, to, std::move(td2), rc.sub(0.0, 0.4));
    SupervisedModel& model = tr.model;
    R.warnings = tr.warnings;
    R.trainSeconds = since(tt);
    // Model label id -> class vocabulary id, and back.
    std::vector<int> modelToClass(model.labels.size()), classToModel(set.vocabulary.size(), kUnlabelled);
    for (std::size_t l = 0; l < model.labels.size(); ++l) {
      modelToClass[l] = static_cast<int>(std::find(set.vocabulary.begin(), set.vocabulary.end(), model.labels[l]) -
                                         set.vocabulary.begin());
      classToModel[modelToClass[l]] = static_cast<int>(l);
    }
    auto toClass = [&](const std::vector<int>& labels) {
      std::vector<int> c(labels.size());
      for (std::size_t f = 0; f < labels.size(); ++f) c[f] = labels[f] >= 0 ? modelToClass[labels[f]] : kUnlabelled;
      return c;
    };

    // Grid search on the validation quarter.
    tt = Clock::now();
    R.weights = model.weights;
    if (options.gridSearch && !valid.empty()) {
      std::vector<Labeling> truths(valid.size());
      std::vector<ValidationShape> vs;
      for (std::size_t k = 0; k < valid.size(); ++k) {
        const auto& src = set.shapes[valid[k]].labels->faceLabels;
        truths[k].faceLabels.resize(src.size());
        // Faces whose label the model lacks can never be right: they map to kUnlabelled.
        for (std::size_t f = 0; f < src.size(); ++f)
          truths[k].faceLabels[f] = src[f] >= 0 ? classToModel[src[f]] : kUnlabelled;
        vs.push_back({&set.shapes[valid[k]].mesh, &truths[k], desc[valid[k]]});
      }
      const GridSearchResult g = gridSearchWeights(model, vs, options.grid, rc.sub(0.4, 0.6));
      R.weights = g.best;
      model.weights = g.best;
    }
    R.gridSeconds = since(tt);

    // Test shapes: knowledge-only labeling per shape, joint labeling per pair.
    tt = Clock::now();
    const int nt = static_cast<int>(test.size());
    std::vector<Eigen::MatrixXd> prob(nt);
    std::vector<std::vector<int>> single(nt);
    R.knowledgeOnlyLabeling.resize(nt);
    for (int k = 0; k < nt; ++k) {
      rc.checkpoint(k, nt, "test shapes");
      const ShapeEntry& e = set.shapes[test[k]];
      prob[k] = labelProbabilities(model, e.mesh, desc[test[k]]);
      single[k] = toClass(labelShape(model, e.mesh, prob[k], R.weights, {}));
      R.knowledgeOnlyLabeling[k] = supervisedLabelingAccuracy(e.mesh, single[k], e.labels->faceLabels);
    }
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < nt; ++a)
      for (int b = a + 1; b < nt; ++b) pairs.emplace_back(a, b);
    if (options.maxTestPairs > 0 && static_cast<int>(pairs.size()) > options.maxTestPairs)
      pairs.resize(options.maxTestPairs);
    R.pairs.resize(pairs.size());
    std::atomic<std::size_t> done{0};
    tbb::parallel_for(0, static_cast<int>(pairs.size()), [&](int p) {
      const auto tp = Clock::now();
      const auto [a, b] = pairs[p];
      const ShapeEntry& A = set.shapes[test[a]];
      const ShapeEntry& B = set.shapes[test[b]];
      std::vector<InterArc> arcs;
      if (!model.pairClassifier.stumps.empty() && R.weights.eta > 0)
        arcs = pairFeatures(model, A.mesh, desc[test[a]], B.mesh, desc[test[b]], options.seed + p, {});
      const JointLabelingResult j = jointLabeling(model, A.mesh, prob[a], B.mesh, prob[b], arcs, R.weights, true, {});
      SupervisedPairScore& s = R.pairs[p];
      s.shapeA = A.name;
      s.shapeB = B.name;
      const std::vector<int> la = toClass(j.labelsA), lb = toClass(j.labelsB);
      s.correspondence = correspondenceAccuracy(A.mesh, la, A.labels->faceLabels, B.mesh, lb, B.labels->faceLabels);
      s.knowledgeOnlyCorrespondence =
          correspondenceAccuracy(A.mesh, single[a], A.labels->faceLabels, B.mesh, single[b], B.labels->faceLabels);
      s.labelingA = supervisedLabelingAccuracy(A.mesh, la, A.labels->faceLabels);
      s.labelingB = supervisedLabelingAccuracy(B.mesh, lb, B.labels->faceLabels);
      s.interArcs = static_cast<int>(j.arcs.size());
      s.seconds = since(tp);
      rc.checkpoint(++done, pairs.size(), "test pairs");
    });
    R.testSeconds = since(tt);
    std::vector<double> c, kc, l;
    for (const auto& s : R.pairs) {
      c.push_back(s.correspondence);
      kc.push_back(s.knowledgeOnlyCorrespondence);
      l.push_back(0.5 * (s.labelingA + s.labelingB));
    }
    R.correspondenceMean = mean(c);
    R.knowledgeOnlyCorrespondenceMean = mean(kc);
    R.labelingMean = mean(l);
    R.knowledgeOnlyLabelingMean = mean(R.knowledgeOnlyLabeling);
    out.runs.push_back(std::move(R));
  }
  std::vector<double> c, kc, l, kl;
  for (const auto& r : out.runs) {
    c.push_back(r.correspondenceMean);
    kc.push_back(r.knowledgeOnlyCorrespondenceMean);
    l.push_back(r.labelingMean);
    kl.push_back(r.knowledgeOnlyLabelingMean);
  }
  out.correspondenceMean = mean(c);
  out.knowledgeOnlyCorrespondenceMean = mean(kc);
  out.labelingMean = mean(l);
  out.knowledgeOnlyLabelingMean = mean(kl);
  out.seconds = since(t0);
  return out;
}

}  // namespace partscope
