// Face descriptors (thesis 3.3): analytic values on a sphere and a plane, scale invariance,
// cache behaviour, determinism across thread counts, bad options.
#include <tbb/global_control.h>

#include <QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "descriptors/face_descriptors.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

// Icosphere of radius r with outward winding, `levels` subdivisions.
Mesh icosphere(int levels, double r = 1.0) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (auto& tri : f) {
      const int a = m(tri[0], tri[1]), b = m(tri[1], tri[2]), c = m(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f = g;
  }
  Mesh::Vertices V(v.size(), 3);
  for (std::size_t i = 0; i < v.size(); ++i) V.row(i) = r * v[i].transpose();
  Mesh::Faces F(f.size(), 3);
  for (std::size_t i = 0; i < f.size(); ++i) F.row(i) << f[i][0], f[i][1], f[i][2];
  return Mesh(V, F, {}, "sphere");
}

Mesh grid(int n, double size = 1.0) {
  Mesh::Vertices V((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) V.row(i * (n + 1) + j) << size * i / n, size * j / n, 0.0;
  Mesh::Faces F(2 * n * n, 3);
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(k++) << a, c, b;
      F.row(k++) << b, c, d;
    }
  return Mesh(V, F, {}, "grid");
}

}  // namespace

class TestSupervisedDescriptors : public QObject {
  Q_OBJECT
 private slots:
  void layout() {
    FaceDescriptorOptions o;
    std::array<int, kNumDescriptorBlocks> b{}, s{};
    descriptorLayout(o, b, s);
    QCOMPARE(s[0], 16);
    QCOMPARE(s[1], 18);
    QCOMPARE(s[2], 3);
    QCOMPARE(s[3], 3);
    QCOMPARE(s[4], 30);
    QCOMPARE(b[4] + s[4], 70);
  }

  void sphereCurvature() {
    // Unit-area units: radius R' = 1/sqrt(4 pi); curvature 1/R' both directions, convex.
    const Mesh m = icosphere(4, 3.0);
    const std::vector<double> radii{0.05, 0.1};
    const Eigen::MatrixXd c = computeCurvatureBlock(m, radii);
    // The icosphere's area is slightly below 4 pi R^2; measure R' from the mesh itself.
    const double kTrue = 1.0 / (3.0 / std::sqrt(m.totalArea()));
    for (std::size_t s = 0; s < radii.size(); ++s)
      for (int f = 0; f < m.numFaces(); f += 97) {
        QVERIFY2(std::abs(c(f, 6 * s + 0) / radii[s] - kTrue) < 0.05 * kTrue, "k1 != 1/R");
        QVERIFY2(std::abs(c(f, 6 * s + 1) / radii[s] - kTrue) < 0.05 * kTrue, "k2 != 1/R");
        QVERIFY(std::abs(c(f, 6 * s + 5) - 1.0) < 0.05);  // shape index of a convex umbilic
        QVERIFY(c(f, 6 * s + 3) > 0.0);                   // positive Gaussian curvature
      }
  }

  void planeFlat() {
    const Mesh m = grid(40);
    const Eigen::MatrixXd c = computeCurvatureBlock(m, {0.05, 0.1});
    QVERIFY(c.cwiseAbs().maxCoeff() < 1e-6);
    const Eigen::MatrixXd p = computePcaBlock(m, {0.1, 0.2});
    // Interior faces: the neighbourhood is planar (l3 = 0), isotropic (l2/l1 ~ 1), normal = e3.
    const int f = 2 * (20 * 40 + 20);
    for (int s = 0; s < 2; ++s) {
      QVERIFY(std::abs(p(f, 4 * s + 0) - 1.0) < 0.2);
      QVERIFY(p(f, 4 * s + 1) < 1e-9);
      QVERIFY(std::abs(p(f, 4 * s + 3) - 1.0) < 1e-9);
    }
  }

  void pcaSphereIsNearlyPlanarAtSmallRadius() {
    const Mesh m = icosphere(4);
    const Eigen::MatrixXd p = computePcaBlock(m, {0.02, 0.4});
    for (int f = 0; f < m.numFaces(); f += 131) {
      QVERIFY(p(f, 1) < 0.05);         // small ball: thin
      QVERIFY(p(f, 4 + 1) > p(f, 1));  // big ball: the curvature shows as thickness
      QVERIFY(p(f, 4 + 3) > 0.95);     // normal along the least-variance axis
    }
  }

  void scaleInvariance() {
    const Mesh a = icosphere(3, 1.0);
    Mesh::Vertices v = a.vertices() * 7.5;
    const Mesh b(v, a.faces());
    const Eigen::MatrixXd ca = computeCurvatureBlock(a, {0.05}), cb = computeCurvatureBlock(b, {0.05});
    QVERIFY((ca - cb).cwiseAbs().maxCoeff() < 1e-6);
    const Eigen::MatrixXd pa = computePcaBlock(a, {0.1}), pb = computePcaBlock(b, {0.1});
    QVERIFY((pa - pb).cwiseAbs().maxCoeff() < 1e-6);
  }

  void fullDescriptorsCacheAndDeterminism() {
    const Mesh m = icosphere(3);
    FaceDescriptorOptions o;
    o.geodesicSamples = 24;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "partscope_test_desc_cache";
    std::filesystem::remove_all(dir);
    o.cacheDir = dir;
    const FaceDescriptors a = computeFaceDescriptors(m, o);
    QVERIFY(!a.fromCache);
    QCOMPARE(a.values.rows(), Eigen::Index(m.numFaces()));
    QVERIFY(a.values.allFinite());
    const FaceDescriptors b = computeFaceDescriptors(m, o);
    QVERIFY(b.fromCache);
    QVERIFY(a.values == b.values);
    // AGD on a sphere is constant up to sampling; the GSC rows each sum to 1 (all area binned).
    const auto agd = a.block(DescriptorBlock::Agd);
    QVERIFY(agd.col(0).minCoeff() > 0.85);
    const auto gsc = a.block(DescriptorBlock::Gsc);
    for (int f = 0; f < m.numFaces(); f += 37) QVERIFY(std::abs(gsc.row(f).sum() - 1.0) < 1e-9);
    // Corrupt the cache file: it is ignored and recomputed.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      ++files;
      std::ofstream(e.path(), std::ios::binary | std::ios::trunc) << "garbage";
    }
    QCOMPARE(files, 1);
    const FaceDescriptors c = computeFaceDescriptors(m, o);
    QVERIFY(!c.fromCache);
    QVERIFY(a.values == c.values);
    // Different options: a different cache entry.
    o.seed = 2;
    QVERIFY(!computeFaceDescriptors(m, o).fromCache);
    // Single thread gives identical values.
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      FaceDescriptorOptions o1 = o;
      o1.seed = 1;
      o1.cacheDir.clear();
      QVERIFY(computeFaceDescriptors(m, o1).values == a.values);
    }
    std::filesystem::remove_all(dir);
  }

  void realMeshInvariants() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const Mesh m = readMesh(test::sharedData() / "labeledDb/Glasses/51.off");
    FaceDescriptorOptions o;
    o.geodesicSamples = 32;
    const FaceDescriptors d = computeFaceDescriptors(m, o);
    QCOMPARE(d.values.rows(), Eigen::Index(m.numFaces()));
    QCOMPARE(d.dims(), 70);
    QVERIFY(d.values.allFinite());
    // Ratios in [0, 1], shape index in [-1, 1], AGD normalised to max 1.
    const auto pca = d.block(DescriptorBlock::Pca);
    QVERIFY(pca.minCoeff() >= 0.0 && pca.maxCoeff() <= 1.0 + 1e-9);
    const auto agd = d.block(DescriptorBlock::Agd);
    QVERIFY(std::abs(agd.col(0).maxCoeff() - 1.0) < 1e-9);
    // Descriptors vary over the shape (not a constant block).
    for (int b = 0; b < kNumDescriptorBlocks; ++b) {
      const auto blk = d.block(DescriptorBlock(b));
      QVERIFY2((blk.colwise().maxCoeff() - blk.colwise().minCoeff()).maxCoeff() > 1e-3,
               descriptorBlockName(DescriptorBlock(b)));
    }
  }

  void badOptions() {
    const Mesh m = icosphere(1);
    FaceDescriptorOptions o;
    o.pcaRadii = {};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeFaceDescriptors(m, o));
    o = {};
    o.curvatureRadii = {-1.0};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeFaceDescriptors(m, o));
    o = {};
    o.geodesicSamples = 2;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeFaceDescriptors(m, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeFaceDescriptors(Mesh(), {}));
  }
};

QTEST_GUILESS_MAIN(TestSupervisedDescriptors)
#include "test_supervised_descriptors.moc"
