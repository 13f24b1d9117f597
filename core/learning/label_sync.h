#pragma once
// Label synchronisation along cross-group matches (pre-registered candidates DS and SYS,
// docs/RESULTS.md "Labels that agree across shapes along the matches"): the rounding step of
// permutation synchronisation [Pachauri, Kondor and Singh 2013] for labels that are right inside each
// group (shape) but may be permuted between groups. One permutation pi_g of the numLabels labels per
// group is chosen to maximise the weighted agreement along the matches,
//   J = sum_a w_a sum_{b in matches[a]} [pi_{g(a)}(l_a) = pi_{g(b)}(l_b)],
// by exact coordinate ascent: starting from the identity, sweeps over the groups in ascending id; the
// terms of J that involve group g (its items' matches and other items' matches into g) form a
// numLabels x numLabels score maximised by the Hungarian method, and the new pi_g is kept only if it
// raises J by more than 1e-12. J never decreases; the loop stops after a sweep without change or
// after maxSweeps sweeps.
#include <Eigen/Core>
#include <vector>

namespace partscope {

struct LabelSyncResult {
  std::vector<int> labels;                    // per item: pi_{g(a)}(l_a)
  std::vector<std::vector<int>> permutation;  // per group, in ascending group id order: label -> new label
  std::vector<int> groups;                    // the group ids of permutation, ascending
  double agreementBefore = 0.0;               // J / (sum_a w_a |matches[a]|) at the identity, in [0, 1]
  double agreementAfter = 0.0;                // the same after the sweeps
  int sweeps = 0;                             // sweeps run (the last one changes nothing when converged)
  bool converged = false;
};

// Pre: labels, group, matches and weights have one entry per item; labels in [0, numLabels); matched
// items are valid indices of another group; weights finite and >= 0; numLabels >= 1; maxSweeps >= 1.
// Throws InvalidInput. Deterministic. Threading: pure.
LabelSyncResult synchronizeGroupLabels(const std::vector<int>& labels, const std::vector<int>& group,
                                       const std::vector<std::vector<int>>& matches, const Eigen::VectorXd& weights,
                                       int numLabels, int maxSweeps = 20);

}  // namespace partscope
