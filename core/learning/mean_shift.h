#pragma once
// Mean-shift mode seeking [Comaniciu and Meer 2002], used by co-segmentation (thesis section 4.3)
// to cluster mesh faces in descriptor space into candidate segments.
//
// Bandwidth: per dimension, a fraction of that dimension's range (the thesis fixes "a percentage of
// the range of each descriptor"); distances are measured after dividing each coordinate by its
// bandwidth, so the kernel is a unit ball. Kernel: flat (uniform in the unit ball), area/point
// weighted.
//
// Performance: naive mean-shift is O(n^2) per iteration and never finishes at 100K points. Points
// are first quantised into bins of binFraction * bandwidth; the density is the weighted bin
// centroids (a kd-tree over them, nanoflann) and the shift is run from every occupied bin, so the
// cost depends on the number of occupied bins (<= a few thousand for 3-D descriptors at fraction
// 0.1), not on n. Every point then takes the mode of its bin. Modes closer than mergeTolerance *
// bandwidth are merged (the heaviest survives), as the field notes advise.
#include <Eigen/Core>
#include <vector>

#include "util/run_control.h"

namespace partscope {

struct MeanShiftOptions {
  double bandwidthFraction = 0.1;  // per dimension: bandwidth = fraction * (max - min); (0, 1]
  Eigen::VectorXd bandwidth;       // explicit per-dimension bandwidth (> 0); overrides the fraction when non-empty
  double binFraction = 0.25;       // bin edge as a fraction of the bandwidth; (0, 1]
  int maxIterations = 100;         // per seed; >= 1
  double convergence = 1e-3;       // stop a seed when its shift is below this, in bandwidth units; > 0
  double mergeTolerance = 0.5;     // merge modes closer than this, in bandwidth units; >= 0
};

struct MeanShiftResult {
  std::vector<int> labels;         // per point: mode id in [0, numModes)
  Eigen::MatrixXd modes;           // numModes x dims, input units, ordered by decreasing weight
  std::vector<double> modeWeight;  // total weight of the points assigned to each mode
  Eigen::VectorXd bandwidth;       // the bandwidth used, per dimension
  int numBins = 0;                 // occupied bins (= seeds)
  int maxIterationsUsed = 0;       // largest number of iterations any seed needed
};

// Clusters the rows of points (n x d). weights: per point, >= 0 (empty = all 1).
// Dimensions with zero range get bandwidth 1 (they cannot separate anything).
// Pre: n >= 1, d >= 1, finite. Throws InvalidInput, Cancelled.
// Threading: single-threaded; deterministic; safe to run several in parallel.
MeanShiftResult meanShift(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights = {},
                          const MeanShiftOptions& options = {}, const RunControl& control = {});

}  // namespace partscope
