#include "learning/label_sync.h"

#include <algorithm>
#include <map>
#include <string>

#include "eval/labeling_accuracy.h"
#include "util/errors.h"

namespace partscope {

LabelSyncResult synchronizeGroupLabels(const std::vector<int>& labels, const std::vector<int>& group,
                                       const std::vector<std::vector<int>>& matches, const Eigen::VectorXd& w, int L,
                                       int maxSweeps) {
  const std::size_t n = labels.size();
  if (group.size() != n || matches.size() != n || static_cast<std::size_t>(w.size()) != n)
    throw InvalidInput("label synchronisation: labels, groups, matches and weights need one entry per item");
  if (L < 1 || maxSweeps < 1) throw InvalidInput("label synchronisation: numLabels and maxSweeps must be >= 1");
  if (!w.allFinite() || (w.array() < 0.0).any())
    throw InvalidInput("label synchronisation: weights must be finite and >= 0");
  for (std::size_t a = 0; a < n; ++a) {
    if (labels[a] < 0 || labels[a] >= L)
      throw InvalidInput("label synchronisation: label " + std::to_string(labels[a]) + " of item " + std::to_string(a) +
                         " is outside [0, " + std::to_string(L) + ")");
    for (int b : matches[a])
      if (b < 0 || static_cast<std::size_t>(b) >= n || group[b] == group[a])
        throw InvalidInput("label synchronisation: item " + std::to_string(a) +
                           " is matched to an invalid item or to its own group");
  }
  LabelSyncResult r;
  std::map<int, int> slot;  // group id -> index in r.groups
  for (int g : group) slot.emplace(g, 0);
  for (auto& [g, k] : slot) {
    k = static_cast<int>(r.groups.size());
    r.groups.push_back(g);
  }
  const int G = static_cast<int>(r.groups.size());
  std::vector<int> gi(n);
  for (std::size_t a = 0; a < n; ++a) gi[a] = slot[group[a]];
  // Per group: the matches (a -> b) that touch it, as (own item, other item, weight of the match).
  struct Term {
    int own, other;
    double weight;
  };
  std::vector<std::vector<Term>> terms(G);
  double total = 0.0;
  for (std::size_t a = 0; a < n; ++a)
    for (int b : matches[a]) {
      terms[gi[a]].push_back({static_cast<int>(a), b, w[a]});
      terms[gi[b]].push_back({b, static_cast<int>(a), w[a]});
      total += w[a];
    }
  std::vector<int> identity(L);
  for (int k = 0; k < L; ++k) identity[k] = k;
  r.permutation.assign(G, identity);
  auto agreement = [&] {
    double j = 0.0;
    for (std::size_t a = 0; a < n; ++a)
      for (int b : matches[a])
        if (r.permutation[gi[a]][labels[a]] == r.permutation[gi[b]][labels[b]]) j += w[a];
    return j;
  };
  r.agreementBefore = total > 0.0 ? agreement() / total : 1.0;
  for (r.sweeps = 1; r.sweeps <= maxSweeps; ++r.sweeps) {
    bool changed = false;
    for (int g = 0; g < G; ++g) {
      // score(c, k): weight of the terms of g that agree when g's label c becomes k.
      Eigen::MatrixXd score = Eigen::MatrixXd::Zero(L, L);
      for (const Term& t : terms[g]) score(labels[t.own], r.permutation[gi[t.other]][labels[t.other]]) += t.weight;
      double current = 0.0;
      for (int c = 0; c < L; ++c) current += score(c, r.permutation[g][c]);
      const AssignmentResult best = hungarianMaximize(score);
      if (best.total > current + 1e-12) {
        r.permutation[g] = best.rowToColumn;
        changed = true;
      }
    }
    if (!changed) {
      r.converged = true;
      break;
    }
  }
  r.sweeps = std::min(r.sweeps, maxSweeps);
  r.agreementAfter = total > 0.0 ? agreement() / total : 1.0;
  r.labels.resize(n);
  for (std::size_t a = 0; a < n; ++a) r.labels[a] = r.permutation[gi[a]][labels[a]];
  return r;
}

}  // namespace partscope
