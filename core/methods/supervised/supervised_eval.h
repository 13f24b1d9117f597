#pragma once
// The thesis 3.5 evaluation protocol for supervised part correspondence: per run a random 60% of
// the class trains (3/4 learn the classifiers, 1/4 choose w_theta, w_l, w_eta by grid search),
// 40% tests; every pair of test shapes is labelled jointly and scored with eq. 3.5
// (correspondence) and eq. 4.12 (labeling, identity matching of label names).
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/shape_set.h"
#include "methods/supervised/supervised.h"

namespace partscope {

struct SupervisedEvalOptions {
  int runs = 5;                  // random splits; >= 1
  std::uint64_t seed = 1;        // splits, sampling, everything
  double trainFraction = 0.6;    // of the loaded shapes; (0, 1)
  double learnFraction = 0.75;   // of the training shapes learn classifiers; rest grid search
  bool gridSearch = true;        // false: fixed options.train.weights, all training shapes learn
  int maxTestPairs = 0;          // 0 = every pair of test shapes; else the first N pairs
  SupervisedTrainOptions train;  // descriptors (cache), boosting, pairing, default weights
  GridSearchOptions grid;
};

struct SupervisedPairScore {
  std::string shapeA, shapeB;
  double correspondence = 0;               // eq. 3.5, joint labeling
  double knowledgeOnlyCorrespondence = 0;  // eq. 3.5, unary + intra only
  double labelingA = 0, labelingB = 0;     // eq. 4.12 of the joint labeling
  int interArcs = 0;
  double seconds = 0;  // pairing + joint labeling
};
struct SupervisedRunResult {
  std::vector<std::string> trainShapes, validationShapes, testShapes;
  JointWeights weights;  // used on the test pairs
  std::vector<SupervisedPairScore> pairs;
  std::vector<double> knowledgeOnlyLabeling;  // eq. 4.12 per test shape, single-shape labeling
  double correspondenceMean = 0, knowledgeOnlyCorrespondenceMean = 0, labelingMean = 0,
         knowledgeOnlyLabelingMean = 0;  // fractions
  std::vector<std::string> warnings;
  double trainSeconds = 0, gridSeconds = 0, testSeconds = 0;
};
struct SupervisedEvalResult {
  std::vector<SupervisedRunResult> runs;
  std::vector<std::string> skipped;  // shapes not loaded or without labels, with the reason
  double correspondenceMean = 0, knowledgeOnlyCorrespondenceMean = 0, labelingMean = 0,
         knowledgeOnlyLabelingMean = 0;  // fractions, mean over runs
  double descriptorSeconds = 0, seconds = 0;
};

// Pre: >= 5 labelled shapes load (so that every split has 2 learn and 2 test shapes).
// Throws InvalidInput, Cancelled. Deterministic for options.seed.
SupervisedEvalResult evaluateSupervised(const ShapeSet& set, const SupervisedEvalOptions& options = {},
                                        const RunControl& control = {});

}  // namespace partscope
