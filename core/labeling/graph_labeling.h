#pragma once
// Multi-label graph-cut energy minimisation [Boykov, Veksler, Zabih 2001] on Boost.Graph's
// boykov_kolmogorov_max_flow. Used by co-segmentation refinement (thesis eq. 4.9-4.11,
// alpha-expansion), supervised joint labeling (eq. 3.1-3.4, alpha-beta swap) and the app's
// boundary smoothing.
//
// Energy: E(l) = sum_u D(u, l_u) + sum_{(u,v) in edges} w_uv * V(l_u, l_v)
//   D: dense unary costs, numNodes x numLabels (row-major), finite, >= 0 after any shift;
//   w_uv >= 0 per edge; V: numLabels x numLabels label cost, V(l,l) = 0, symmetric.
// alpha-expansion requires V to be a metric (checked); alpha-beta swap needs only a semi-metric.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "util/run_control.h"

namespace partscope {

struct LabelingProblem {
  int numNodes = 0;
  int numLabels = 0;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> unary;  // numNodes x numLabels
  std::vector<int> edgeU, edgeV;                                                 // undirected edges, u != v
  std::vector<double> edgeWeight;                                                // w_uv >= 0
  Eigen::MatrixXd labelCost;  // numLabels x numLabels; empty = Potts (1 off the diagonal)
};

struct GraphLabelingOptions {
  int maxCycles = 20;               // full sweeps over labels (or label pairs); >= 1
  double relativeTolerance = 1e-9;  // stop when a cycle improves the energy by less than this fraction
  std::vector<int> initialLabels;   // empty = argmin of the unary term
  std::vector<int> allowedLabels;   // empty = all; restricts the moves to these labels
};

struct GraphLabelingResult {
  std::vector<int> labels;  // per node
  double energy = 0.0;      // E(labels)
  double initialEnergy = 0.0;
  int cycles = 0;
  std::vector<double> energyPerCycle;
};

// Energy of a labeling. Pre: labels.size() == numNodes, ids in range.
double labelingEnergy(const LabelingProblem& problem, const std::vector<int>& labels);

// Throws InvalidInput (sizes, negative weights, non-finite costs, non-metric V for expansion),
// Cancelled. Threading: single-threaded; safe to run several problems in parallel.
GraphLabelingResult alphaExpansion(const LabelingProblem& problem, const GraphLabelingOptions& options = {},
                                   const RunControl& control = {});
GraphLabelingResult alphaBetaSwap(const LabelingProblem& problem, const GraphLabelingOptions& options = {},
                                  const RunControl& control = {});

// Contracts a problem over groups of nodes that must share one label: node g of the result is
// group g, its unary the sum of its members' unaries, and an edge between two groups carries the
// summed weights of the edges between their members (edges inside a group vanish: they cost nothing
// while the group has one label). For every labeling l of the groups, E_contracted(l) equals the
// energy of l expanded to the nodes, so minimising the contracted problem minimises E over the
// labelings that are constant on every group. group: per node, in [0, numGroups); a group without a
// node gets zero unaries and no edge. Edges come out sorted by (u, v), u < v. Throws InvalidInput.
LabelingProblem contractLabelingProblem(const LabelingProblem& problem, const std::vector<int>& group, int numGroups);

}  // namespace partscope
