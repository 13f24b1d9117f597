#include "eval/labeling_accuracy.h"

#include <algorithm>
#include <limits>
#include <string>

#include "util/errors.h"

namespace partscope {

AssignmentResult hungarianMaximize(const Eigen::MatrixXd& score) {
  if (!score.allFinite()) throw InvalidInput("hungarianMaximize: non-finite score");
  const int rows = static_cast<int>(score.rows()), cols = static_cast<int>(score.cols());
  AssignmentResult r;
  r.rowToColumn.assign(rows, -1);
  if (rows == 0 || cols == 0) return r;
  // Square cost matrix (minimisation), padded with zeros: a row matched to a padding column is
  // unmatched. Shortest augmenting paths with potentials u, v (1-based arrays, e-maxx form).
  const int n = std::max(rows, cols);
  const double big = score.maxCoeff();
  auto cost = [&](int i, int j) { return (i < rows && j < cols) ? big - score(i, j) : big; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = p[j] - 1, c = j - 1;
    if (i < rows && c < cols) {
      r.rowToColumn[i] = c;
      r.total += score(i, c);
    }
  }
  return r;
}

double labelingAccuracy(const Eigen::VectorXd& areas, const std::vector<int>& found, const std::vector<int>& truth,
                        const std::vector<int>& foundToTruth) {
  if (static_cast<std::size_t>(areas.size()) != found.size() || found.size() != truth.size())
    throw InvalidInput("labelingAccuracy: areas, found and truth sizes differ");
  double good = 0.0, total = 0.0;
  for (std::size_t f = 0; f < found.size(); ++f) {
    if (truth[f] < 0) continue;
    total += areas[f];
    const int l = found[f];
    if (l >= 0) {
      if (l >= static_cast<int>(foundToTruth.size())) throw InvalidInput("labelingAccuracy: found label out of range");
      if (foundToTruth[l] == truth[f]) good += areas[f];
    }
  }
  return total > 0.0 ? good / total : 0.0;
}

Eigen::MatrixXd setLabelOverlap(const std::vector<LabeledShapeView>& shapes, int numRows, int numCols) {
  if (numRows < 0 || numCols < 0) throw InvalidInput("setLabelOverlap: negative label count");
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(numRows, numCols);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const LabeledShapeView& sh = shapes[i];
    if (!sh.faceAreas || !sh.found || !sh.truth) throw InvalidInput("setLabelOverlap: null shape view");
    const std::vector<int>&a = *sh.found, &b = *sh.truth;
    const Eigen::VectorXd& w = *sh.faceAreas;
    if (a.size() != b.size() || static_cast<Eigen::Index>(a.size()) != w.size())
      throw InvalidInput("setLabelOverlap: labelings and face areas of shape " + std::to_string(i) + " differ in size");
    const double total = w.sum();
    if (!(total > 0.0)) continue;
    for (std::size_t f = 0; f < a.size(); ++f)
      if (a[f] >= 0 && a[f] < numRows && b[f] >= 0 && b[f] < numCols)
        overlap(a[f], b[f]) += w[static_cast<Eigen::Index>(f)] / total;
  }
  return overlap;
}

SetAccuracyResult setLabelingAccuracy(const std::vector<LabeledShapeView>& shapes, int numFound, int numTruth) {
  if (numFound < 0 || numTruth < 0) throw InvalidInput("setLabelingAccuracy: negative label count");
  // score(l, t) = sum over shapes of area(found l and truth t) / labelled area of the shape: the
  // total of the matched scores is then the sum of the per-shape accuracies.
  Eigen::MatrixXd score = Eigen::MatrixXd::Zero(numFound, numTruth);
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const auto& sh = shapes[s];
    if (!sh.faceAreas || !sh.found || !sh.truth) throw InvalidInput("setLabelingAccuracy: null shape view");
    const std::size_t F = sh.found->size();
    if (static_cast<std::size_t>(sh.faceAreas->size()) != F || sh.truth->size() != F)
      throw InvalidInput("setLabelingAccuracy: shape " + std::to_string(s) + ": areas, found and truth sizes differ");
    double total = 0.0;
    for (std::size_t f = 0; f < F; ++f) {
      const int l = (*sh.found)[f], t = (*sh.truth)[f];
      if (l < -1 || l >= numFound || t < -1 || t >= numTruth)
        throw InvalidInput("setLabelingAccuracy: shape " + std::to_string(s) + ": label id out of range");
      if (t >= 0) total += (*sh.faceAreas)[f];
    }
    if (total <= 0.0) continue;
    for (std::size_t f = 0; f < F; ++f) {
      const int l = (*sh.found)[f], t = (*sh.truth)[f];
      if (l >= 0 && t >= 0) score(l, t) += (*sh.faceAreas)[f] / total;
    }
  }
  SetAccuracyResult r;
  r.foundToTruth = hungarianMaximize(score).rowToColumn;
  double sum = 0.0;
  for (const auto& sh : shapes) {
    r.perShape.push_back(labelingAccuracy(*sh.faceAreas, *sh.found, *sh.truth, r.foundToTruth));
    sum += r.perShape.back();
  }
  r.mean = shapes.empty() ? 0.0 : sum / static_cast<double>(shapes.size());
  return r;
}

}  // namespace partscope
