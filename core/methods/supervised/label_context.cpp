#include "methods/supervised/label_context.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "util/errors.h"

namespace partscope {

int contextDiffusionIterations(double radius, int faces) {
  const double n = std::ceil(1.7 * radius * radius * std::max(0, faces));
  return static_cast<int>(std::clamp(n, 1.0, 3000.0));
}

Eigen::MatrixXd diffuseOverFaces(const Mesh& mesh, const Eigen::MatrixXd& values, int iterations) {
  const int F = mesh.numFaces();
  if (values.rows() != F)
    throw InvalidInput("diffuseOverFaces: " + std::to_string(values.rows()) + " rows for " + std::to_string(F) +
                       " faces");
  const FaceAdjacency& adj = mesh.adjacency();
  const Eigen::VectorXd& a = mesh.faceAreas();
  // Weights of the averaging step; a face of zero area (degenerate) still counts with a tiny
  // weight so that an isolated degenerate face keeps its value instead of dividing by zero.
  const double eps = 1e-12 * std::max(mesh.totalArea(), 1e-300) / std::max(F, 1);
  std::vector<double> weight(static_cast<std::size_t>(F)), norm(static_cast<std::size_t>(F));
  for (int f = 0; f < F; ++f) weight[static_cast<std::size_t>(f)] = a[f] + eps;
  for (int f = 0; f < F; ++f) {
    double s = weight[static_cast<std::size_t>(f)];
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) s += weight[static_cast<std::size_t>(adj.neighbours[k])];
    norm[static_cast<std::size_t>(f)] = 1.0 / s;
  }
  // Plain loops, no allocation per face (a 30K-face mesh takes ~1000 steps at the larger radius).
  // The sums run in the same order for every column, so results do not depend on the threads.
  const Eigen::Index C = values.cols();
  Eigen::MatrixXd cur = values, next(values.rows(), C);
  for (int it = 0; it < iterations; ++it) {
    tbb::parallel_for(0, F, [&](int f) {
      const double wf = weight[static_cast<std::size_t>(f)], nf = norm[static_cast<std::size_t>(f)];
      for (Eigen::Index j = 0; j < C; ++j) {
        double s = wf * cur(f, j);
        for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
          const int g = adj.neighbours[k];
          s += weight[static_cast<std::size_t>(g)] * cur(g, j);
        }
        next(f, j) = s * nf;
      }
    });
    std::swap(cur, next);
  }
  return cur;
}

Eigen::MatrixXd labelContextFeatures(const Mesh& mesh, const Eigen::MatrixXd& P, const LabelContextOptions& o) {
  if (P.rows() != mesh.numFaces())
    throw InvalidInput("label context: " + std::to_string(P.rows()) + " probability rows for " +
                       std::to_string(mesh.numFaces()) + " faces");
  for (double r : o.radii)
    if (!(r > 0.0)) throw InvalidInput("label context: radii must be > 0");
  const Eigen::Index K = P.cols();
  Eigen::MatrixXd C(P.rows(), K * static_cast<Eigen::Index>(1 + o.radii.size()));
  C.leftCols(K) = P;
  // Radii in increasing order reuse the previous diffusion (the steps add up).
  std::vector<std::size_t> order(o.radii.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return o.radii[x] < o.radii[y]; });
  Eigen::MatrixXd cur = P;
  int done = 0;
  for (std::size_t i : order) {
    const int want = contextDiffusionIterations(o.radii[i], mesh.numFaces());
    cur = diffuseOverFaces(mesh, cur, want - done);
    done = want;
    C.middleCols(K * static_cast<Eigen::Index>(1 + i), K) = cur;
  }
  return C;
}

}  // namespace partscope
