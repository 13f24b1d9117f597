#include "geometry/geodesics.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "geometry/laplacian.h"
#include "util/errors.h"

namespace partscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Multi-source Dijkstra on a CSR graph with a binary heap and lazy deletion.
Eigen::VectorXd dijkstra(int n, const std::vector<int>& offsets, const std::vector<int>& targets,
                         const std::vector<double>& weights, const std::vector<int>& sources, const RunControl& control,
                         const char* stage, const std::vector<double>* offsets0 = nullptr,
                         std::vector<int>* nearest = nullptr) {
  Eigen::VectorXd dist = Eigen::VectorXd::Constant(n, kInf);
  if (nearest) nearest->assign(static_cast<std::size_t>(n), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const int s = sources[i];
    const double d0 = offsets0 ? (*offsets0)[i] : 0.0;
    if (d0 < dist[s]) {
      dist[s] = d0;
      if (nearest) (*nearest)[static_cast<std::size_t>(s)] = static_cast<int>(i);
      heap.push({d0, s});
    }
  }
  std::size_t settled = 0;
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v]) continue;
    if ((++settled & 0xfff) == 0) control.checkpoint(settled, static_cast<std::size_t>(n), stage);
    for (int e = offsets[v]; e < offsets[v + 1]; ++e) {
      const int w = targets[e];
      const double nd = d + weights[e];
      if (nd < dist[w]) {
        dist[w] = nd;
        if (nearest) (*nearest)[static_cast<std::size_t>(w)] = (*nearest)[static_cast<std::size_t>(v)];
        heap.push({nd, w});
      }
    }
  }
  return dist;
}

void checkSources(const std::vector<int>& sources, int n, const char* what) {
  for (int s : sources)
    if (s < 0 || s >= n)
      throw InvalidInput(std::string(what) + ": source " + std::to_string(s) + " out of range [0, " +
                         std::to_string(n) + ")");
}

}  // namespace

std::vector<double> dualGraphWeights(const Mesh& mesh) {
  const FaceAdjacency& adj = mesh.adjacency();
  const auto& F = mesh.faces();
  const auto& C = mesh.faceCentroids();
  std::vector<double> w(adj.neighbours.size());
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Eigen::Vector3d cf = C.row(f).transpose();
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      const Eigen::Vector3d cg = C.row(g).transpose();
      // The shared edge: a pair of common vertex ids whose length is this entry's edge length
      // (a duplicated face shares three edges with its twin, one entry per edge).
      double best = kInf;
      Eigen::Vector3d mid = Eigen::Vector3d::Zero();
      for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
          const int a = F(f, i), b = F(f, j);
          if (a == b) continue;
          bool ha = false, hb = false;
          for (int k = 0; k < 3; ++k) {
            ha |= F(g, k) == a;
            hb |= F(g, k) == b;
          }
          if (!ha || !hb) continue;
          const Eigen::Vector3d pa = mesh.vertex(a), pb = mesh.vertex(b);
          const double mismatch = std::abs((pa - pb).norm() - adj.edgeLength[e]);
          if (mismatch < best) {
            best = mismatch;
            mid = 0.5 * (pa + pb);
          }
        }
      w[e] = std::isfinite(best) ? (cf - mid).norm() + (mid - cg).norm() : (cf - cg).norm();
    }
  }
  return w;
}

Eigen::VectorXd faceGeodesicDistances(const Mesh& mesh, const std::vector<int>& sourceFaces,
                                      const RunControl& control) {
  const int m = mesh.numFaces();
  checkSources(sourceFaces, m, "faceGeodesicDistances");
  control.throwIfCancelled();
  if (sourceFaces.empty()) return Eigen::VectorXd::Constant(m, kInf);
  const FaceAdjacency& adj = mesh.adjacency();
  return dijkstra(m, adj.offsets, adj.neighbours, dualGraphWeights(mesh), sourceFaces, control, "geodesics");
}

Eigen::VectorXd faceGeodesicDistancesWithOffsets(const Mesh& mesh, const std::vector<int>& sourceFaces,
                                                 const std::vector<double>& sourceOffsets, const RunControl& control) {
  const int m = mesh.numFaces();
  checkSources(sourceFaces, m, "faceGeodesicDistances");
  if (sourceOffsets.size() != sourceFaces.size())
    throw InvalidInput("faceGeodesicDistancesWithOffsets: " + std::to_string(sourceFaces.size()) + " sources but " +
                       std::to_string(sourceOffsets.size()) + " offsets");
  for (double x : sourceOffsets)
    if (!(x >= 0.0) || !std::isfinite(x))
      throw InvalidInput("faceGeodesicDistancesWithOffsets: offsets must be finite and >= 0");
  control.throwIfCancelled();
  if (sourceFaces.empty()) return Eigen::VectorXd::Constant(m, kInf);
  const FaceAdjacency& adj = mesh.adjacency();
  return dijkstra(m, adj.offsets, adj.neighbours, dualGraphWeights(mesh), sourceFaces, control, "geodesics",
                  &sourceOffsets);
}

Eigen::VectorXd vertexGeodesicDistances(const Mesh& mesh, const std::vector<int>& sourceVertices,
                                        const RunControl& control, std::vector<int>* nearestSource) {
  const int n = mesh.numVertices();
  checkSources(sourceVertices, n, "vertexGeodesicDistances");
  control.throwIfCancelled();
  if (sourceVertices.empty()) {
    if (nearestSource) nearestSource->assign(static_cast<std::size_t>(n), -1);
    return Eigen::VectorXd::Constant(n, kInf);
  }
  // Unique undirected edges, then CSR in both directions.
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(mesh.numFaces()) * 3);
  const auto& F = mesh.faces();
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<int> offsets(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : edges) {
    ++offsets[a + 1];
    ++offsets[b + 1];
  }
  for (int v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  std::vector<int> targets(offsets[n]);
  std::vector<double> weights(offsets[n]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& [a, b] : edges) {
    const double l = (mesh.vertex(a) - mesh.vertex(b)).norm();
    targets[fill[a]] = b;
    weights[fill[a]++] = l;
    targets[fill[b]] = a;
    weights[fill[b]++] = l;
  }
  return dijkstra(n, offsets, targets, weights, sourceVertices, control, "geodesics", nullptr, nearestSource);
}

// ------------------------------------------------------------------------------------------------
// Heat method.

struct HeatGeodesicSolver::Impl {
  int n = 0;
  double t = 0.0;
  Mesh::Vertices V;
  Mesh::Faces F;
  Mesh::Vertices normals;
  Eigen::VectorXd areas;                         // extrinsic face areas (gradient)
  Eigen::Matrix<double, Eigen::Dynamic, 3> cot;  // mollified cotangent of the angle at corner k of face f
  std::vector<int> component;                    // per vertex, -1 when unused
  int numComponents = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> heat;     // M + t L
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> poisson;  // L + eps M
};

HeatGeodesicSolver::HeatGeodesicSolver(const Mesh& mesh, const HeatGeodesicOptions& options, const RunControl& control)
    : m_impl(std::make_unique<Impl>()) {
  if (mesh.numFaces() < 1) throw InvalidInput("HeatGeodesicSolver: the mesh has no faces");
  if (!(options.timeFactor > 0.0) || !std::isfinite(options.timeFactor))
    throw InvalidInput("HeatGeodesicSolver: timeFactor must be > 0");
  Impl& s = *m_impl;
  s.n = mesh.numVertices();
  s.V = mesh.vertices();
  s.F = mesh.faces();
  s.normals = mesh.faceNormals();
  s.areas = mesh.faceAreas();
  const int m = mesh.numFaces();

  // Stiffness L (positive semi-definite cotan Laplacian) and lumped mass M. Unused vertices: identity rows keep
  // the systems non-singular (their distance is +inf anyway).
  const CotanLaplacian lap = mollifiedCotanLaplacian(mesh, options.mollifyFactor, "HeatGeodesicSolver", control);
  s.cot = lap.cot;
  const double h = lap.meanEdgeLength;
  const Eigen::SparseMatrix<double>& L = lap.stiffness;
  Eigen::SparseMatrix<double> M(s.n, s.n);
  std::vector<Eigen::Triplet<double>> mt;
  for (int v = 0; v < s.n; ++v) mt.emplace_back(v, v, lap.mass[v]);
  M.setFromTriplets(mt.begin(), mt.end());

  s.t = options.timeFactor * h * h;
  s.heat.compute(M + s.t * L);
  if (s.heat.info() != Eigen::Success) throw SolverError("HeatGeodesicSolver: heat system factorisation failed");
  control.throwIfCancelled();
  // L is singular (constants per component); a tiny mass shift makes it definite without moving
  // the solution beyond a per-component constant, which the source shift removes.
  s.poisson.compute(L + 1e-10 * M / (h * h));
  if (s.poisson.info() != Eigen::Success) throw SolverError("HeatGeodesicSolver: Poisson system factorisation failed");

  // Vertex components through faces (union-find).
  std::vector<int> parent(static_cast<std::size_t>(s.n));
  for (int v = 0; v < s.n; ++v) parent[v] = v;
  std::function<int(int)> find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(static_cast<std::size_t>(s.n), 0);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      used[s.F(f, k)] = 1;
      const int a = find(s.F(f, k)), b = find(s.F(f, (k + 1) % 3));
      if (a != b) parent[a] = b;
    }
  s.component.assign(static_cast<std::size_t>(s.n), -1);
  std::vector<int> id(static_cast<std::size_t>(s.n), -1);
  for (int v = 0; v < s.n; ++v) {
    if (!used[v]) continue;
    const int r = find(v);
    if (id[r] < 0) id[r] = s.numComponents++;
    s.component[v] = id[r];
  }
}

HeatGeodesicSolver::~HeatGeodesicSolver() = default;
HeatGeodesicSolver::HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept = default;
HeatGeodesicSolver& HeatGeodesicSolver::operator=(HeatGeodesicSolver&&) noexcept = default;

int HeatGeodesicSolver::numVertices() const { return m_impl->n; }
double HeatGeodesicSolver::timeStep() const { return m_impl->t; }

Eigen::VectorXd HeatGeodesicSolver::distances(const std::vector<int>& sourceVertices) const {
  const Impl& s = *m_impl;
  checkSources(sourceVertices, s.n, "HeatGeodesicSolver::distances");
  Eigen::VectorXd out = Eigen::VectorXd::Constant(s.n, kInf);
  if (sourceVertices.empty()) return out;
  // 1. Heat flow from the sources.
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(s.n);
  for (int v : sourceVertices) u0[v] = 1.0;
  const Eigen::VectorXd u = s.heat.solve(u0);
  // 2. Normalised negative gradient per face, 3. its integrated divergence per vertex.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(s.n);
  const int m = static_cast<int>(s.F.rows());
  for (int f = 0; f < m; ++f) {
    if (!(s.areas[f] > 0.0)) continue;  // degenerate: no gradient; the mollified L still links it
    const Eigen::Vector3d nf = s.normals.row(f).transpose();
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = s.V.row(s.F(f, k)).transpose();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) g += u[s.F(f, k)] * nf.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
    g /= 2.0 * s.areas[f];
    const double gn = g.norm();
    if (!(gn > 0.0) || !std::isfinite(gn)) continue;
    const Eigen::Vector3d X = -g / gn;
    for (int k = 0; k < 3; ++k) {
      const int i = s.F(f, k);
      const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      // Crane et al. 2013, sec. 3.2: 1/2 sum cot(theta_1) (e1 . X) + cot(theta_2) (e2 . X), theta_j the
      // angle opposite e_j: e1 is opposite corner k+2, e2 opposite corner k+1.
      div[i] += 0.5 * (s.cot(f, (k + 2) % 3) * e1.dot(X) + s.cot(f, (k + 1) % 3) * e2.dot(X));
    }
  }
  // 4. L phi = -div (L positive semi-definite, Crane's Laplacian is -L).
  const Eigen::VectorXd phi = s.poisson.solve(-div);
  // 5. Per component, the nearest source at 0.
  std::vector<double> shift(static_cast<std::size_t>(s.numComponents), kInf);
  for (int v : sourceVertices)
    if (s.component[v] >= 0) shift[s.component[v]] = std::min(shift[s.component[v]], phi[v]);
  for (int v = 0; v < s.n; ++v) {
    const int c = s.component[v];
    if (c < 0 || !std::isfinite(shift[c])) continue;
    out[v] = std::max(0.0, phi[v] - shift[c]);
  }
  for (int v : sourceVertices) out[v] = 0.0;
  return out;
}

}  // namespace partscope
