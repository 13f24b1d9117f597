// Tests of core/geometry: ray casting, shape diameter function, geodesics, upright helpers.
// Synthetic meshes with analytic answers first, then invariants on a few real meshes.
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <numeric>
#include <random>
#include <thread>

#include "geometry/coalign.h"
#include "geometry/geodesics.h"
#include "geometry/ray_caster.h"
#include "geometry/shape_diameter.h"
#include "geometry/upright.h"
#include "geometry/view_direction.h"
#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"
#include "util/run_control.h"

using namespace partscope;

namespace {

using partscope::test::icosphere;

constexpr double kPi = std::numbers::pi;

// Triangulated grid on a rectangle in the plane y = 0 with n x n cells, normals +y... unless
// flipped. Spans [x0, x0 + w] x [z0, z0 + w].
struct Builder {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  // A quad grid over corner + s * du + t * dv, s, t in [0, 1]; normals along du x dv.
  void grid(const Eigen::Vector3d& corner, const Eigen::Vector3d& du, const Eigen::Vector3d& dv, int nu, int nv) {
    const int base = static_cast<int>(v.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) v.push_back(corner + du * (double(i) / nu) + dv * (double(j) / nv));
    auto id = [&](int i, int j) { return base + j * (nu + 1) + i; };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
  }
  Mesh build() const {
    Mesh::Vertices V(static_cast<Eigen::Index>(v.size()), 3);
    for (std::size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
    Mesh::Faces F(static_cast<Eigen::Index>(f.size()), 3);
    for (std::size_t i = 0; i < f.size(); ++i) F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
    return Mesh(std::move(V), std::move(F));
  }
};

// Closed box [0, sx] x [0, sy] x [0, sz] with outward normals, n cells per side on every face (a
// triangle soup per side: the sides do not share vertices, which the ray caster does not need).
Mesh box(double sx, double sy, double sz, int n) {
  Builder b;
  const Eigen::Vector3d X(sx, 0, 0), Y(0, sy, 0), Z(0, 0, sz), O(0, 0, 0);
  b.grid(O, Z, X, n, n);      // bottom y = 0, normal Z x X = +Y ... flipped below
  b.grid(O + Y, X, Z, n, n);  // top y = sy, normal X x Z = -Y ... flipped below
  b.grid(O, X, Y, n, n);      // z = 0, normal X x Y = +Z
  b.grid(O + Z, Y, X, n, n);  // z = sz, normal Y x X = -Z
  b.grid(O, Y, Z, n, n);      // x = 0, normal Y x Z = +X
  b.grid(O + X, Z, Y, n, n);  // x = sx, normal Z x Y = -X
  // Every grid above has its normal pointing inwards: flip all faces to make them outward.
  for (auto& tri : b.f) std::swap(tri[1], tri[2]);
  return b.build();
}

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double y : x) s += y;
  return s / static_cast<double>(x.size());
}

// Independent model of Shapira's estimator for rays whose lengths are known analytically: the
// robust weighted mean of {length(theta_i)} over the cone pattern.
template <class Fn>
double modelSdf(const ShapeDiameterOptions& o, Fn length) {
  const auto cone = shapeDiameterCone(o);
  std::vector<double> l, w;
  for (const auto& c : cone) {
    l.push_back(length(c.theta));
    w.push_back(1.0 / c.theta);
  }
  std::vector<double> s = l;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  const double med = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  const double mu = mean(l);
  double var = 0;
  for (double x : l) var += (x - mu) * (x - mu);
  const double sd = std::sqrt(var / n);
  double sw = 0, swl = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!o.rejectOutliers || n <= 2 || std::abs(l[i] - med) <= sd) {
      sw += w[i];
      swl += w[i] * l[i];
    }
  return swl / sw;
}

std::filesystem::path realMesh(const char* cls, const char* id) {
  return test::sharedData() / "labeledDb" / cls / (std::string(id) + ".off");
}

}  // namespace

class TestGeometry : public QObject {
  Q_OBJECT

 private slots:
  // ---------------------------------------------------------------------------------- ray caster
  void rayCasterKnownHits_data();
  void rayCasterKnownHits();
  void rayCasterEmbreeMatchesBruteForce();
  void rayCasterSkipsAndLimits();
  void rayCasterBadInput();
  void rayCasterConcurrentQueries();

  // ------------------------------------------------------------------------------ shape diameter
  void sdfConePattern();
  void sdfSphere_data();
  void sdfSphere();
  void sdfSlabThickness_data();
  void sdfSlabThickness();
  void sdfScalesWithMesh();
  void sdfEmbreeMatchesBruteForce();
  void sdfDeterministicAcrossThreadCounts();
  void sdfDegenerateFaces();
  void sdfOpenMesh();
  void sdfNormalizedRange();
  void sdfBadOptions();
  void sdfCancel();
  void sdfRealMeshInvariants();

  // ---------------------------------------------------------------------------------- geodesics
  void faceGeodesicsPlaneVsEuclidean();
  void faceGeodesicsComponentsAndNonManifold();
  void faceGeodesicsBadInput();
  void vertexGeodesicsGrid();
  void heatGeodesicsPlane();
  void heatGeodesicsSphere();
  void heatGeodesicsRobustness();
  void heatVsDijkstraRealMesh();

  // ---------------------------------------------------------------------------------- upright
  void uprightBox();
  void uprightComponents();
  void uprightBadOptions();
  void upAxisPyramidAndPlate();
  void upAxisRealMeshes();

  // ---------------------------------------------------------------------------- co-alignment
  void coalignRecoversRotation();
  void coalignIsDeterministicAndThreadIndependent();
  void coalignedUpVote();
  void coalignedFacePositionsAgree();
  void coalignBadInput();
  void homeViewAvoidsEdgeOn_data();
  void homeViewAvoidsEdgeOn();
  void axisViewsAreTheSixSides_data();
  void axisViewsAreTheSixSides();
  void facesViewLooksAtTheFacesFromOutside();

  // ------------------------------------------------------------------------- meshes with defects
  void defectMeshes_data();
  void defectMeshes();
};

// ------------------------------------------------------------------------------------ ray caster

void TestGeometry::rayCasterKnownHits_data() {
  QTest::addColumn<int>("backend");
  QTest::newRow("embree") << int(RayCasterBackend::Embree);
  QTest::newRow("brute force") << int(RayCasterBackend::BruteForce);
}

void TestGeometry::rayCasterKnownHits() {
  QFETCH(int, backend);
  const Mesh m = box(2.0, 1.0, 3.0, 2);
  const RayCaster rc(m, {static_cast<RayCasterBackend>(backend)});
  QCOMPARE(rc.numFaces(), m.numFaces());
  // From outside along -y onto the top y = 1 at (0.3, 0.7): distance 4.
  Ray r;
  r.origin = {0.3, 5.0, 0.7};
  r.direction = {0, -1, 0};
  RayHit h = rc.closestHit(r);
  QVERIFY(h.hit());
  QVERIFY(std::abs(h.distance - 4.0) < 1e-5);
  QVERIFY(std::abs(m.faceCentroids()(h.face, 1) - 1.0) < 1e-12);  // a face of the top
  // From inside towards +x: the wall x = 2 at distance 1.5.
  r.origin = {0.5, 0.5, 1.0};
  r.direction = Eigen::Vector3d(1, 0, 0);
  h = rc.closestHit(r);
  QVERIFY(h.hit());
  QVERIFY(std::abs(h.distance - 1.5) < 1e-5);
  QVERIFY(m.faceNormals().row(h.face).dot(r.direction.transpose()) > 0.99);  // inner side of +x wall
  // Oblique: from the centre towards (1, 1, 1)/sqrt(3) -> leaves through y = 1 at t = 0.5 sqrt(3).
  r.origin = {1.0, 0.5, 1.5};
  r.direction = Eigen::Vector3d(1, 1, 1).normalized();
  h = rc.closestHit(r);
  QVERIFY(h.hit());
  QVERIFY(std::abs(h.distance - 0.5 * std::sqrt(3.0)) < 1e-5);
  // Away from the mesh: a miss.
  r.origin = {0.5, 5.0, 0.5};
  r.direction = {0, 1, 0};
  h = rc.closestHit(r);
  QVERIFY(!h.hit());
  QVERIFY(std::isinf(h.distance));
}

void TestGeometry::rayCasterEmbreeMatchesBruteForce() {
  const Mesh m = icosphere(2, 1.5, {0.2, -0.1, 0.3});  // 320 faces
  const RayCaster embree(m), brute(m, {RayCasterBackend::BruteForce});
  QCOMPARE(brute.backend(), RayCasterBackend::BruteForce);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-2.5, 2.5);
  std::normal_distribution<double> N(0.0, 1.0);
  std::vector<Ray> rays(3000);
  for (Ray& r : rays) {
    r.origin = {U(rng), U(rng), U(rng)};
    r.direction = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();
  }
  std::vector<RayHit> a(rays.size()), b(rays.size());
  embree.closestHits(rays, a);
  brute.closestHits(rays, b);
  int hits = 0, sameFace = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    QCOMPARE(a[i].hit(), b[i].hit());
    if (!a[i].hit()) continue;
    ++hits;
    QVERIFY2(std::abs(a[i].distance - b[i].distance) < 1e-5 * (1.0 + b[i].distance), qPrintable(QString::number(i)));
    sameFace += a[i].face == b[i].face;
  }
  QVERIFY(hits > 300);            // the test is about hits: enough random rays meet the sphere
  QVERIFY(sameFace >= hits - 2);  // only exact edge ties may pick the other face
}

void TestGeometry::rayCasterSkipsAndLimits() {
  const Mesh m = box(1.0, 1.0, 1.0, 1);
  for (auto backend : {RayCasterBackend::Embree, RayCasterBackend::BruteForce}) {
    const RayCaster rc(m, {backend});
    // Start on the centroid of a bottom face, going up: without skipping the face itself is hit
    // at t ~ 0 (or the ray starts on it); ignoring it gives the top at distance 1.
    int bottom = -1;
    for (int f = 0; f < m.numFaces(); ++f)
      if (m.faceNormals()(f, 1) < -0.99) bottom = f;
    QVERIFY(bottom >= 0);
    Ray r;
    r.origin = m.faceCentroids().row(bottom).transpose();
    r.direction = {0, 1, 0};
    r.ignoreFace = bottom;
    RayHit h = rc.closestHit(r);
    QVERIFY(h.hit());
    QVERIFY(h.face != bottom);
    QVERIFY(std::abs(h.distance - 1.0) < 1e-5);
    // tMax below the distance: a miss; tMin past the top: a miss.
    r.tMax = 0.9;
    QVERIFY(!rc.closestHit(r).hit());
    r.tMax = std::numeric_limits<double>::infinity();
    r.tMin = 1.1;
    QVERIFY(!rc.closestHit(r).hit());
    // From below the box, tMin skips the bottom (distance 1) and returns the top (distance 2).
    r = Ray{};
    r.origin = {0.3, -1.0, 0.4};
    r.direction = {0, 1, 0};
    QVERIFY(std::abs(rc.closestHit(r).distance - 1.0) < 1e-5);
    r.tMin = 1.5;
    QVERIFY(std::abs(rc.closestHit(r).distance - 2.0) < 1e-5);
  }
}

void TestGeometry::rayCasterBadInput() {
  const Mesh m = box(1.0, 1.0, 1.0, 1);
  const RayCaster rc(m);
  std::vector<Ray> rays(3);
  std::vector<RayHit> hits(2);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, rc.closestHits(rays, hits));
  // Unusable rays report misses rather than garbage.
  Ray r;
  r.origin = {0.5, 0.5, 0.5};
  r.direction = Eigen::Vector3d::Zero();
  QVERIFY(!rc.closestHit(r).hit());
  r.direction = {std::nan(""), 0, 1};
  QVERIFY(!rc.closestHit(r).hit());
  // An empty mesh builds and never hits.
  const RayCaster empty(Mesh{});
  r.direction = {0, 0, 1};
  QVERIFY(!empty.closestHit(r).hit());
}

void TestGeometry::rayCasterConcurrentQueries() {
  const Mesh m = icosphere(3, 1.0);
  const RayCaster rc(m);
  std::vector<Ray> rays(4000);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  for (Ray& r : rays) r.direction = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();  // from the centre
  std::vector<RayHit> serial(rays.size()), parallel(rays.size());
  rc.closestHits(rays, serial);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = static_cast<std::size_t>(t); i < rays.size(); i += 4) parallel[i] = rc.closestHit(rays[i]);
    });
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    QCOMPARE(parallel[i].face, serial[i].face);
    QCOMPARE(parallel[i].distance, serial[i].distance);
    // The polyhedron is inscribed in the unit sphere: every distance in (inradius, 1].
    QVERIFY(serial[i].distance <= 1.0 + 1e-6 && serial[i].distance > 0.95);
  }
}

// -------------------------------------------------------------------------------- shape diameter

void TestGeometry::sdfConePattern() {
  ShapeDiameterOptions o;
  const auto cone = shapeDiameterCone(o);
  QCOMPARE(int(cone.size()), 30);
  for (const auto& c : cone) {
    QVERIFY(c.theta > 0.0 && c.theta <= o.coneAngle / 2 + 1e-12);
    QCOMPARE(c.weight, 1.0 / c.theta);
  }
  // Vogel's spiral mapped onto the cone: tan(theta_i) = (i + 1/2) / N * tan(half angle).
  for (std::size_t i = 0; i < cone.size(); ++i)
    QVERIFY(std::abs(std::tan(cone[i].theta) - (i + 0.5) / 30.0 * std::tan(o.coneAngle / 2)) < 1e-12);
  o.raysPerFace = 1;
  QCOMPARE(int(shapeDiameterCone(o).size()), 1);
}

void TestGeometry::sdfSphere_data() {
  QTest::addColumn<double>("coneDegrees");
  QTest::addColumn<double>("tolerance");  // relative
  QTest::newRow("narrow cone: the diameter") << 6.0 << 0.01;
  QTest::newRow("default cone") << 120.0 << 0.03;
  QTest::newRow("wide cone") << 160.0 << 0.03;
}

void TestGeometry::sdfSphere() {
  // From a point of a sphere, the ray at angle theta to the inward normal is the chord 2 r cos(theta):
  // the SDF is the robust weighted mean of those chords (exactly 2r for a narrow cone).
  QFETCH(double, coneDegrees);
  QFETCH(double, tolerance);
  const double r = 1.7;
  const Mesh m = icosphere(4, r);  // 5120 faces; centroids sit 0.1% inside the sphere
  ShapeDiameterOptions o;
  o.coneAngle = coneDegrees * kPi / 180.0;
  const ShapeDiameterResult res = computeShapeDiameter(m, o);
  QCOMPARE(res.values.size(), Eigen::Index(m.numFaces()));
  QCOMPARE(res.facesWithoutHit, std::size_t(0));
  QCOMPARE(res.degenerateFaces, std::size_t(0));
  const double expected = modelSdf(o, [&](double th) { return 2 * r * std::cos(th); });
  if (coneDegrees < 10) QVERIFY(std::abs(expected - 2 * r) < 0.005 * 2 * r);
  // Per face the polygonal sphere and the rotated pattern perturb the chords a little; on average
  // the model holds tightly.
  double worst = 0, sum = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    worst = std::max(worst, std::abs(res.values[f] - expected) / expected);
    sum += res.values[f];
  }
  const double avgError = std::abs(sum / m.numFaces() - expected) / expected;
  QVERIFY2(worst < tolerance && avgError < 0.005,
           qPrintable(QString("expected %1, worst relative error %2, mean %3").arg(expected).arg(worst).arg(avgError)));
}

void TestGeometry::sdfSlabThickness_data() {
  QTest::addColumn<double>("coneDegrees");
  QTest::newRow("narrow cone: the thickness") << 6.0;
  QTest::newRow("default cone") << 120.0;
}

void TestGeometry::sdfSlabThickness() {
  // A 20 x 1 x 20 slab: far from its rim, a ray at angle theta crosses it in t / cos(theta).
  QFETCH(double, coneDegrees);
  const double t = 1.0;
  const Mesh m = box(20.0, t, 20.0, 20);
  ShapeDiameterOptions o;
  o.coneAngle = coneDegrees * kPi / 180.0;
  const auto res = computeShapeDiameter(m, o);
  const double expected = modelSdf(o, [&](double th) { return t / std::cos(th); });
  if (coneDegrees < 10) QVERIFY(std::abs(expected - t) < 0.005 * t);
  int checked = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const Eigen::Vector3d c = m.faceCentroids().row(f).transpose();
    const bool large = std::abs(m.faceNormals()(f, 1)) > 0.99;
    if (!large || c.x() < 5 || c.x() > 15 || c.z() < 5 || c.z() > 15) continue;  // > 2 t tan(60) from the rim
    ++checked;
    QVERIFY2(std::abs(res.values[f] - expected) < 1e-3 * expected,
             qPrintable(QString("face %1: %2 vs %3").arg(f).arg(res.values[f]).arg(expected)));
  }
  QVERIFY(checked > 100);
}

void TestGeometry::sdfScalesWithMesh() {
  // The SDF is a length: scaling the mesh by 3 scales every value by 3; normalized is unchanged.
  Mesh a = box(2.0, 0.5, 1.0, 6);
  Mesh::Vertices V = a.vertices() * 3.0;
  Mesh b(V, a.faces());
  const auto ra = computeShapeDiameter(a), rb = computeShapeDiameter(b);
  for (int f = 0; f < a.numFaces(); ++f) {
    QVERIFY(std::abs(rb.values[f] - 3.0 * ra.values[f]) < 1e-5 * rb.values[f]);
    QVERIFY(std::abs(rb.normalized[f] - ra.normalized[f]) < 1e-5);
  }
}

void TestGeometry::sdfEmbreeMatchesBruteForce() {
  // A non-convex test object: two boxes of different thickness side by side, plus a sphere.
  Builder bld;
  Mesh parts[2] = {box(1.0, 0.3, 1.0, 3), icosphere(2, 0.4, {2.0, 0.5, 0.5})};
  for (const Mesh& p : parts) {
    const int base = static_cast<int>(bld.v.size());
    for (int v = 0; v < p.numVertices(); ++v) bld.v.push_back(p.vertex(v));
    for (int f = 0; f < p.numFaces(); ++f)
      bld.f.push_back({base + p.faces()(f, 0), base + p.faces()(f, 1), base + p.faces()(f, 2)});
  }
  const Mesh m = bld.build();
  const RayCaster brute(m, {RayCasterBackend::BruteForce});
  ShapeDiameterOptions o;
  o.raysPerFace = 20;
  const auto fast = computeShapeDiameter(m, o);
  const auto slow = computeShapeDiameter(m, brute, o);
  QCOMPARE(fast.facesWithoutHit, slow.facesWithoutHit);
  int differ = 0;
  for (int f = 0; f < m.numFaces(); ++f) differ += !(std::abs(fast.values[f] - slow.values[f]) < 1e-4);
  QVERIFY2(differ <= 2, qPrintable(QString::number(differ)));  // float vs double at an exact edge tie at most
  // A caster for another mesh is refused.
  const RayCaster other(box(1, 1, 1, 1));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(m, other, o));
}

void TestGeometry::sdfDeterministicAcrossThreadCounts() {
  Mesh m = box(3.0, 0.7, 1.3, 8);
  if (test::haveSharedData() && std::filesystem::exists(realMesh("Plier", "201")))
    m = readMesh(realMesh("Plier", "201"));
  ShapeDiameterResult one, two, again, otherSeed;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = computeShapeDiameter(m);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    two = computeShapeDiameter(m);
    again = computeShapeDiameter(m);
    ShapeDiameterOptions o;
    o.seed = 99;
    otherSeed = computeShapeDiameter(m, o);
  }
  for (int f = 0; f < m.numFaces(); ++f) {
    const bool same = (std::isnan(one.values[f]) && std::isnan(two.values[f])) || one.values[f] == two.values[f];
    QVERIFY2(same, qPrintable(QString("face %1").arg(f)));
    QVERIFY((std::isnan(one.values[f]) && std::isnan(again.values[f])) || one.values[f] == again.values[f]);
  }
  QCOMPARE(one.facesWithoutHit, two.facesWithoutHit);
  // The seed does rotate the pattern: another seed changes values somewhere (at a rim / corner).
  int changed = 0;
  for (int f = 0; f < m.numFaces(); ++f) changed += std::abs(otherSeed.values[f] - one.values[f]) > 1e-9;
  QVERIFY(changed > 0);
}

void TestGeometry::sdfDegenerateFaces() {
  const Mesh s = icosphere(2, 1.0);
  Mesh::Vertices V = s.vertices();
  Mesh::Faces F(s.numFaces() + 2, 3);
  F.topRows(s.numFaces()) = s.faces();
  const int a = s.faces()(0, 0), b = s.faces()(0, 1);
  F.row(s.numFaces()) << a, b, a;  // zero area, shares edge (a, b) with face 0 and its neighbour
  // An isolated degenerate face on three new collinear vertices.
  V.conservativeResize(V.rows() + 3, 3);
  V.row(V.rows() - 3) << 5, 5, 5;
  V.row(V.rows() - 2) << 6, 6, 6;
  V.row(V.rows() - 1) << 7, 7, 7;
  F.row(s.numFaces() + 1) << int(V.rows() - 3), int(V.rows() - 2), int(V.rows() - 1);
  const Mesh m(V, F);
  const auto res = computeShapeDiameter(m);
  QCOMPARE(res.degenerateFaces, std::size_t(2));
  QCOMPARE(res.facesWithoutHit, std::size_t(0));
  const int d = s.numFaces();
  // The mean of its (two) neighbours' values.
  const FaceAdjacency& adj = m.adjacency();
  QVERIFY(adj.degree(d) >= 2);
  double sum = 0;
  for (int e = adj.offsets[d]; e < adj.offsets[d + 1]; ++e) sum += res.values[adj.neighbours[e]];
  QVERIFY(std::abs(res.values[d] - sum / adj.degree(d)) < 1e-12);
  QVERIFY(std::isnan(res.values[d + 1]));
  QVERIFY(std::isnan(res.normalized[d + 1]));
  for (int f = 0; f < s.numFaces(); ++f) QVERIFY(std::isfinite(res.values[f]));
}

void TestGeometry::sdfOpenMesh() {
  // A flat sheet: no ray hits anything -> every value NaN and counted.
  Builder b;
  b.grid({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 4, 4);
  const Mesh sheet = b.build();
  const auto rs = computeShapeDiameter(sheet);
  QCOMPARE(rs.facesWithoutHit, std::size_t(sheet.numFaces()));
  for (int f = 0; f < sheet.numFaces(); ++f) QVERIFY(std::isnan(rs.values[f]) && std::isnan(rs.normalized[f]));
  // A box without its top: bottom faces still see the walls; some faces near the opening may not.
  Mesh closed = box(1.0, 1.0, 1.0, 4);
  std::vector<int> keep;
  for (int f = 0; f < closed.numFaces(); ++f)
    if (closed.faceNormals()(f, 1) < 0.99) keep.push_back(f);
  Mesh::Faces F(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = closed.faces().row(keep[i]);
  const Mesh open(closed.vertices(), F);
  const auto ro = computeShapeDiameter(open);
  QVERIFY(ro.facesWithoutHit < std::size_t(open.numFaces()));
  for (int f = 0; f < open.numFaces(); ++f)
    if (std::isfinite(ro.values[f])) QVERIFY(ro.values[f] > 0 && ro.values[f] < 2.0 * std::sqrt(3.0));
}

void TestGeometry::sdfNormalizedRange() {
  const Mesh m = box(4.0, 0.5, 1.0, 6);  // thin and thick directions: a spread of values
  const auto res = computeShapeDiameter(m);
  double lo = 1, hi = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    QVERIFY(std::isfinite(res.normalized[f]));
    lo = std::min(lo, res.normalized[f]);
    hi = std::max(hi, res.normalized[f]);
  }
  QCOMPARE(lo, 0.0);
  QVERIFY(std::abs(hi - 1.0) < 1e-12);
  // Monotone in the raw value, and the log curve: the midpoint maps to log(3) / log(5).
  const double vmin = res.values.minCoeff(), vmax = res.values.maxCoeff();
  for (int f = 0; f < m.numFaces(); ++f) {
    const double x = (res.values[f] - vmin) / (vmax - vmin);
    QVERIFY(std::abs(res.normalized[f] - std::log(4 * x + 1) / std::log(5.0)) < 1e-12);
  }
}

void TestGeometry::sdfBadOptions() {
  const Mesh m = box(1, 1, 1, 1);
  ShapeDiameterOptions o;
  o.coneAngle = 0.0;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(m, o));
  o.coneAngle = kPi;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(m, o));
  o.coneAngle = std::nan("");
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(m, o));
  o = {};
  o.raysPerFace = 0;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(m, o));
  o.raysPerFace = -3;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeDiameterCone(o));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeShapeDiameter(Mesh{}));
}

void TestGeometry::sdfCancel() {
  const Mesh m = icosphere(3, 1.0);
  auto token = std::make_shared<CancelToken>();
  token->cancel();
  RunControl control([](double, std::string_view) {}, token);
  QVERIFY_THROWS_EXCEPTION(Cancelled, computeShapeDiameter(m, {}, control));
  // Progress reaches 1 on a normal run.
  double last = 0;
  std::mutex mu;
  RunControl progress(
      [&](double f, std::string_view) {
        std::lock_guard lock(mu);
        last = std::max(last, f);
      },
      nullptr, std::chrono::milliseconds(0));
  computeShapeDiameter(m, {}, progress);
  QVERIFY(last > 0.99);
}

void TestGeometry::sdfRealMeshInvariants() {
  PARTSCOPE_REQUIRE_SHARED_DATA();
  for (const auto& [cls, id] : {std::pair{"Plier", "201"}, std::pair{"Glasses", "41"}}) {
    const auto path = realMesh(cls, id);
    if (!std::filesystem::exists(path)) QSKIP("mesh missing");
    const Mesh m = readMesh(path);
    const auto res = computeShapeDiameter(m);
    QCOMPARE(res.values.size(), Eigen::Index(m.numFaces()));
    int finite = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      if (!std::isfinite(res.values[f])) continue;
      ++finite;
      QVERIFY(res.values[f] > 0 && res.values[f] <= m.boundingDiagonal() * 1.0001);
      QVERIFY(res.normalized[f] >= 0 && res.normalized[f] <= 1);
    }
    const auto nan = std::size_t(m.numFaces() - finite);
    QVERIFY(nan >= res.facesWithoutHit && nan <= res.facesWithoutHit + res.degenerateFaces);
    // Real closed, outward-oriented meshes: nearly every face sees an inner wall.
    QVERIFY2(finite > 0.97 * m.numFaces(), qPrintable(QString("%1 of %2").arg(finite).arg(m.numFaces())));
  }
}

// ------------------------------------------------------------------------------------ geodesics

namespace {
Mesh planeGrid(int n, double size) {
  Builder b;
  b.grid({0, 0, 0}, {size, 0, 0}, {0, 0, size}, n, n);
  return b.build();
}
}  // namespace

void TestGeometry::faceGeodesicsPlaneVsEuclidean() {
  // On a plane the true geodesic is the straight line. A dual-graph path is never shorter. On a
  // grid of equilateral triangles the dual graph is the honeycomb lattice (centroid, edge midpoint
  // and centroid are collinear), whose distortion is 2/sqrt(3) across the bonds and at worst 4/3
  // along a bond direction (one straight bond, then two at 60 degrees advancing half a bond each),
  // plus at most one bond (h / sqrt(3)) for where the path starts in that pattern.
  const int n = 40;
  const double h = 1.0 / n;
  Builder b;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) b.v.push_back({(i + 0.5 * j) * h, 0.0, j * h * std::sqrt(3.0) / 2});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      b.f.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
      b.f.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  const Mesh m = b.build();
  const int src = 2 * (n * (n / 2) + n / 3);
  const Eigen::VectorXd d = faceGeodesicDistances(m, {src});
  QCOMPARE(d[src], 0.0);
  double worstRatio = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const double e = (m.faceCentroids().row(f) - m.faceCentroids().row(src)).norm();
    QVERIFY(std::isfinite(d[f]));
    QVERIFY(d[f] >= e - 1e-12);
    QVERIFY2(d[f] <= 4.0 / 3.0 * e + h / std::sqrt(3.0),
             qPrintable(QString("face %1: %2 vs %3").arg(f).arg(d[f]).arg(e)));
    if (e > 0.3) worstRatio = std::max(worstRatio, d[f] / e);
  }
  QVERIFY(worstRatio > 1.3);  // the bias exists (the graph is not the plane) and reaches its bound
  // Multi-source: the minimum of the single-source fields.
  const int src2 = 2 * (n * (n - 3) + n - 4);
  const Eigen::VectorXd d2 = faceGeodesicDistances(m, {src2}), both = faceGeodesicDistances(m, {src, src2, src});
  for (int f = 0; f < m.numFaces(); ++f) QVERIFY(std::abs(both[f] - std::min(d[f], d2[f])) < 1e-12);
  // Weights: neighbours' centroids are h / sqrt(3) apart, through the shared edge's midpoint.
  const auto w = dualGraphWeights(m);
  for (double x : w) QVERIFY(std::abs(x - h / std::sqrt(3.0)) < 1e-12);
  // A right-triangle grid: the path between the two halves of a cell crosses the diagonal midpoint.
  const Mesh grid = planeGrid(4, 1.0);
  const auto wg = dualGraphWeights(grid);
  const FaceAdjacency& adj = grid.adjacency();
  bool seen = false;
  for (int e = adj.offsets[0]; e < adj.offsets[1]; ++e)
    if (adj.neighbours[e] == 1) {
      seen = true;
      QVERIFY(std::abs(wg[e] - 2.0 * std::sqrt(2.0) * 0.25 / 6.0) < 1e-12);  // 2 x |(h/6, -h/6)|
    }
  QVERIFY(seen);
}

void TestGeometry::faceGeodesicsComponentsAndNonManifold() {
  const Mesh a = icosphere(1, 1.0), b = icosphere(1, 1.0, {5, 0, 0});
  const Mesh m = test::joinedMeshes(a, b);
  const Eigen::VectorXd d = faceGeodesicDistances(m, {0});
  for (int f = 0; f < a.numFaces(); ++f) QVERIFY(std::isfinite(d[f]) && d[f] < kPi * 1.3);
  for (int f = a.numFaces(); f < m.numFaces(); ++f) QVERIFY(std::isinf(d[f]) && d[f] > 0);
  // Sources in both: everything finite.
  const Eigen::VectorXd d2 = faceGeodesicDistances(m, {0, a.numFaces() + 3});
  for (int f = 0; f < m.numFaces(); ++f) QVERIFY(std::isfinite(d2[f]));
  // Non-manifold: three fins on one edge (0,1) plus a duplicated face; all reachable.
  Mesh::Vertices V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1, 0.5, 3, 0;
  Mesh::Faces F(5, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 2, 1, 2, 1, 5;
  const Mesh nm(V, F);
  const Eigen::VectorXd dn = faceGeodesicDistances(nm, {2});
  for (int f = 0; f < nm.numFaces(); ++f) QVERIFY(std::isfinite(dn[f]));
  // Fin 2 to fin 1 crosses the shared edge at its midpoint (0.5, 0, 0).
  const Eigen::Vector3d mid(0.5, 0, 0);
  const Eigen::Vector3d c2 = nm.faceCentroids().row(2).transpose(), c1 = nm.faceCentroids().row(1).transpose();
  QVERIFY(std::abs(dn[1] - ((c2 - mid).norm() + (mid - c1).norm())) < 1e-12);
  const Eigen::VectorXd dv = vertexGeodesicDistances(nm, {5});
  for (int v = 0; v < nm.numVertices(); ++v) QVERIFY(std::isfinite(dv[v]));
}

void TestGeometry::faceGeodesicsBadInput() {
  const Mesh m = planeGrid(2, 1.0);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, faceGeodesicDistances(m, {-1}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, faceGeodesicDistances(m, {m.numFaces()}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, vertexGeodesicDistances(m, {m.numVertices()}));
  const Eigen::VectorXd none = faceGeodesicDistances(m, {}, {});  // (sources, control): must compile
  for (int f = 0; f < m.numFaces(); ++f) QVERIFY(std::isinf(none[f]));
  auto token = std::make_shared<CancelToken>();
  token->cancel();
  QVERIFY_THROWS_EXCEPTION(Cancelled, faceGeodesicDistances(m, {0}, RunControl({}, token)));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, HeatGeodesicSolver(Mesh{}));
  HeatGeodesicOptions o;
  o.timeFactor = 0;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, HeatGeodesicSolver(m, o));
  const HeatGeodesicSolver solver(m);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, solver.distances({-2}));
}

void TestGeometry::vertexGeodesicsGrid() {
  // Grid with one diagonal per cell: along grid lines and along the diagonal direction the edge
  // path is exact; elsewhere it lies between the Euclidean and the L1-like bound.
  const int n = 10;
  const Mesh m = planeGrid(n, 1.0);
  const Eigen::VectorXd d = vertexGeodesicDistances(m, {0});
  for (int v = 0; v < m.numVertices(); ++v) {
    const int i = v % (n + 1), j = v / (n + 1);
    const double x = double(i) / n, z = double(j) / n;
    const double e = std::hypot(x, z);
    QVERIFY(d[v] >= e - 1e-12);
    // Best edge path: min(i, j) diagonal steps then straight ones.
    const double exact = (std::sqrt(2.0) * std::min(i, j) + std::abs(i - j)) / n;
    QVERIFY(std::abs(d[v] - exact) < 1e-12);
  }
  // Two sources at the ends of the bottom row: every vertex of that row (away from the middle) is
  // nearest to the source on its side; the distances are the minimum of both fields.
  std::vector<int> nearest;
  const int right = n;
  const Eigen::VectorXd two = vertexGeodesicDistances(m, {0, right}, {}, &nearest);
  const Eigen::VectorXd fromRight = vertexGeodesicDistances(m, {right});
  QCOMPARE(nearest.size(), static_cast<std::size_t>(m.numVertices()));
  for (int v = 0; v < m.numVertices(); ++v) {
    QVERIFY(std::abs(two[v] - std::min(d[v], fromRight[v])) < 1e-12);
    if (std::abs(d[v] - fromRight[v]) > 1e-9) QCOMPARE(nearest[v], d[v] < fromRight[v] ? 0 : 1);
  }
}

void TestGeometry::heatGeodesicsPlane() {
  // Heat method vs Euclidean on a plane: accurate away from the source and the boundary
  // (Neumann boundary condition bends isolines slightly near the border).
  const int n = 40;
  const Mesh m = planeGrid(n, 1.0);
  const int src = (n + 1) * (n / 2) + n / 2;  // centre vertex
  const HeatGeodesicSolver solver(m);
  QVERIFY(solver.timeStep() > 0);
  const Eigen::VectorXd d = solver.distances({src});
  const Eigen::VectorXd dj = vertexGeodesicDistances(m, {src});
  double errHeat = 0, errDijkstra = 0;
  int count = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const double e = (m.vertex(v) - m.vertex(src)).norm();
    QVERIFY(std::isfinite(d[v]) && d[v] >= 0);
    if (e < 0.1 || e > 0.4) continue;  // away from the source and the border
    ++count;
    errHeat += std::abs(d[v] - e) / e;
    errDijkstra += std::abs(dj[v] - e) / e;
  }
  errHeat /= count;
  errDijkstra /= count;
  QVERIFY2(errHeat < 0.03, qPrintable(QString("heat %1 dijkstra %2").arg(errHeat).arg(errDijkstra)));
  QVERIFY(errDijkstra > 0.02);     // the edge-graph metric is biased on this grid ...
  QVERIFY(errHeat < errDijkstra);  // ... and the heat method is closer to the truth
  QCOMPARE(d[src], 0.0);
}

void TestGeometry::heatGeodesicsSphere() {
  // Great-circle distance r * angle on a sphere from a vertex.
  const double r = 2.0;
  const Mesh m = icosphere(4, r);
  const HeatGeodesicSolver solver(m);
  const Eigen::VectorXd d = solver.distances({0});
  const Eigen::Vector3d p0 = m.vertex(0).normalized();
  double err = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const double g = r * std::acos(std::clamp(m.vertex(v).normalized().dot(p0), -1.0, 1.0));
    err += std::abs(d[v] - g);
  }
  err /= m.numVertices();
  QVERIFY2(err < 0.02 * kPi * r, qPrintable(QString::number(err)));
}

void TestGeometry::heatGeodesicsRobustness() {
  // Degenerate faces, two components and an unused vertex: finite where reachable, inf elsewhere.
  const Mesh s = icosphere(2, 1.0), t = icosphere(1, 1.0, {4, 0, 0});
  const Mesh two = test::joinedMeshes(s, t);
  Mesh::Vertices V = two.vertices();
  V.conservativeResize(V.rows() + 1, 3);
  V.row(V.rows() - 1) << 9, 9, 9;  // unused
  Mesh::Faces F(two.numFaces() + 2, 3);
  F.topRows(two.numFaces()) = two.faces();
  F.row(two.numFaces()) << s.faces()(0, 0), s.faces()(0, 1), s.faces()(0, 0);  // zero area
  const int a = s.faces()(5, 0), b = s.faces()(5, 1);
  F.row(two.numFaces() + 1) << a, b, a;
  const Mesh m(V, F);
  const HeatGeodesicSolver solver(m);
  const Eigen::VectorXd d = solver.distances({0});
  for (int v = 0; v < s.numVertices(); ++v) QVERIFY(std::isfinite(d[v]) && d[v] >= 0 && d[v] < 1.2 * kPi);
  for (int v = s.numVertices(); v < m.numVertices(); ++v) QVERIFY(std::isinf(d[v]));
  const Eigen::VectorXd d2 = solver.distances({0, s.numVertices()});
  for (int v = 0; v + 1 < m.numVertices(); ++v) QVERIFY(std::isfinite(d2[v]));
  QVERIFY(std::isinf(d2[m.numVertices() - 1]));
}

void TestGeometry::heatVsDijkstraRealMesh() {
  PARTSCOPE_REQUIRE_SHARED_DATA();
  const auto path = realMesh("Plier", "201");
  if (!std::filesystem::exists(path)) QSKIP("mesh missing");
  const Mesh m = readMesh(path);
  const HeatGeodesicSolver solver(m);
  const int src = m.faces()(0, 0);
  const Eigen::VectorXd heat = solver.distances({src}), dijkstra = vertexGeodesicDistances(m, {src});
  double rel = 0;
  int count = 0, above = 0;
  const double diag = m.boundingDiagonal();
  for (int v = 0; v < m.numVertices(); ++v) {
    if (!std::isfinite(dijkstra[v])) {
      QVERIFY(std::isinf(heat[v]));
      continue;
    }
    QVERIFY(std::isfinite(heat[v]));
    if (dijkstra[v] < 0.1 * diag) continue;
    ++count;
    rel += std::abs(heat[v] - dijkstra[v]) / dijkstra[v];
    above += heat[v] > 1.02 * dijkstra[v];  // Dijkstra on edges overestimates: heat should rarely exceed it
  }
  QVERIFY(count > 100);
  rel /= count;
  QVERIFY2(rel < 0.15, qPrintable(QString::number(rel)));
  QVERIFY2(above < 0.1 * count, qPrintable(QString("%1 of %2").arg(above).arg(count)));
}

// ------------------------------------------------------------------------------------- upright

namespace {
// Square pyramid: base [-1, 1]^2 at z = 0, apex (0, 0, 1.5); outward normals.
Mesh pyramid() {
  Mesh::Vertices V(5, 3);
  V << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 1.5;
  Mesh::Faces F(6, 3);
  F << 0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  return Mesh(V, F);
}
}  // namespace

void TestGeometry::uprightBox() {
  const Mesh m = box(2.0, 1.0, 1.5, 4);  // y in [0, 1]
  const UprightResult r = computeUpright(m);
  QVERIFY((r.up - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // Base = exactly the bottom faces (side centroids are >= 1/12 above the floor, > 2%).
  std::vector<int> bottom;
  for (int f = 0; f < m.numFaces(); ++f)
    if (m.faceNormals()(f, 1) < -0.99) bottom.push_back(f);
  QCOMPARE(r.baseFaces, bottom);
  for (int f = 0; f < m.numFaces(); ++f) {
    const double y = m.faceCentroids()(f, 1), ny = m.faceNormals()(f, 1);
    QVERIFY(std::abs(r.height[f] - y) < 1e-12);
    QVERIFY(std::abs(r.normalAngle[f] - std::acos(std::clamp(ny, -1.0, 1.0))) < 1e-9);
    QVERIFY(r.baseDistance[f] >= 0 && r.baseDistance[f] <= 1);
    if (ny < -0.99) QCOMPARE(r.baseDistance[f], 0.0);
  }
  QVERIFY(std::abs(r.baseDistance.maxCoeff() - 1.0) < 1e-12);
  // Top faces are the farthest: every top face beyond every side face's lower half.
  double minTop = 1, maxLowSide = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (m.faceNormals()(f, 1) > 0.99) minTop = std::min(minTop, r.baseDistance[f]);
    if (std::abs(m.faceNormals()(f, 1)) < 0.01 && m.faceCentroids()(f, 1) < 0.5)
      maxLowSide = std::max(maxLowSide, r.baseDistance[f]);
  }
  QVERIFY(minTop > maxLowSide);
  // The raw maximum: at least the height (1) plus some way across the top.
  QVERIFY(r.rawMaxBaseDistance > 1.0 && r.rawMaxBaseDistance < 1.0 + 2.5 * 1.34);
  // Another up: -y turns the box over (the top becomes the base).
  UprightOptions o;
  o.up = {0, -3, 0};  // normalised on entry
  const UprightResult flipped = computeUpright(m, o);
  for (int f : flipped.baseFaces) QVERIFY(m.faceNormals()(f, 1) > 0.99);
}

void TestGeometry::uprightComponents() {
  // A box with a sphere floating 1 above it: the sphere's field continues from its lowest faces
  // at (about) their straight-line gap to the box top, not at infinity.
  const Mesh b = box(2.0, 1.0, 2.0, 4), s = icosphere(2, 0.5, {1.0, 2.5, 1.0});
  const Mesh m = test::joinedMeshes(b, s);
  QCOMPARE(m.numComponents(), 7);  // the test box is a soup of six sides, plus the sphere
  const UprightResult r = computeUpright(m);
  for (int f = 0; f < m.numFaces(); ++f) QVERIFY(std::isfinite(r.baseDistance[f]));
  double sphereMin = std::numeric_limits<double>::infinity(), boxTopMax = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const double raw = r.baseDistance[f] * r.rawMaxBaseDistance;
    if (f >= b.numFaces())
      sphereMin = std::min(sphereMin, raw);
    else
      boxTopMax = std::max(boxTopMax, raw);
  }
  QVERIFY(sphereMin > 1.0 + 1.0 - 0.05);  // box height + gap, at least
  QVERIFY(sphereMin < boxTopMax + 1.5);
  // Geodesic offsets overload: offsets add to graph distances.
  const Eigen::VectorXd d0 = faceGeodesicDistances(b, {0}), d1 = faceGeodesicDistancesWithOffsets(b, {0}, {0.25});
  for (int f = 0; f < b.numFaces(); ++f)
    QVERIFY((std::isinf(d0[f]) && std::isinf(d1[f])) || std::abs(d1[f] - d0[f] - 0.25) < 1e-12);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, faceGeodesicDistancesWithOffsets(b, {0}, {-1.0}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, faceGeodesicDistancesWithOffsets(b, {0, 1}, {0.0}));
}

void TestGeometry::uprightBadOptions() {
  const Mesh m = box(1, 1, 1, 1);
  UprightOptions o;
  o.up = Eigen::Vector3d::Zero();
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeUpright(m, o));
  o.up = {0, std::nan(""), 0};
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeUpright(m, o));
  o = {};
  o.baseFraction = 1.0;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeUpright(m, o));
  o.baseFraction = -0.1;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeUpright(m, o));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, computeUpright(Mesh{}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, estimateUpAxis(Mesh{}));
  // baseFraction 0 still yields a base: the lowest faces.
  o = {};
  o.baseFraction = 0.0;
  QVERIFY(!computeUpright(m, o).baseFaces.empty());
}

void TestGeometry::upAxisPyramidAndPlate() {
  // A pyramid stands on its square base (apex up), whatever the prior.
  const Mesh p = pyramid();
  std::vector<UpAxisCandidate> cands;
  Eigen::Vector3d up = estimateUpAxis(p, Eigen::Vector3d::UnitY(), &cands);
  QVERIFY2((up - Eigen::Vector3d::UnitZ()).norm() < 1e-9,
           qPrintable(QString("%1 %2 %3").arg(up.x()).arg(up.y()).arg(up.z())));
  QCOMPARE(int(cands.size()), 12);
  // Rotated arbitrarily, the (PCA) estimate follows the rotation.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  up = estimateUpAxis(test::movedMesh(p, R, {3, -1, 2}));
  QVERIFY2(up.dot(R * Eigen::Vector3d::UnitZ()) > 0.999,
           qPrintable(QString::number(up.dot(R * Eigen::Vector3d::UnitZ()))));
  // A plate is equally stable on both faces: the prior's sign wins.
  const Mesh plate = box(4.0, 0.2, 2.0, 2);
  QVERIFY((estimateUpAxis(plate) - Eigen::Vector3d::UnitY()).norm() < 1e-9);
  QVERIFY((estimateUpAxis(plate, -Eigen::Vector3d::UnitY()) + Eigen::Vector3d::UnitY()).norm() < 1e-9);
  // ... and a plate lying on its side is put flat, whatever the prior.
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  up = estimateUpAxis(test::movedMesh(plate, Rz));
  QVERIFY(std::abs(up.x()) > 0.999);
  // computeUpright with estimateUp uses it.
  UprightOptions o;
  o.estimateUp = true;
  QVERIFY((computeUpright(test::movedMesh(p, R)).up - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  QVERIFY(computeUpright(test::movedMesh(p, R), o).up.dot(R * Eigen::Vector3d::UnitZ()) > 0.999);
}

void TestGeometry::upAxisRealMeshes() {
  // Real meshes (one per class): the estimate is one of the unit candidates, and it is
  // equivariant: rotating the mesh and the prior by 90 degrees about x rotates the answer.
  // (Which way the PSB shapes stand is not uniform: Chair/Teddy are +y, Table/Human are +z in
  // the files; the heuristic finds the physically stable pose, see upright.h.)
  PARTSCOPE_REQUIRE_SHARED_DATA();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  int checked = 0;
  for (const char* cls : {"Chair", "Table", "Cup", "Human"}) {
    std::vector<std::filesystem::path> offs;
    for (const auto& f : std::filesystem::directory_iterator(test::sharedData() / "labeledDb" / cls))
      if (f.path().extension() == ".off") offs.push_back(f.path());
    if (offs.empty()) continue;
    std::sort(offs.begin(), offs.end());
    const Mesh m = readMesh(offs.front());
    std::vector<UpAxisCandidate> cands;
    const Eigen::Vector3d up = estimateUpAxis(m, Eigen::Vector3d::UnitY(), &cands);
    QVERIFY(std::abs(up.norm() - 1.0) < 1e-12);
    QVERIFY(std::any_of(cands.begin(), cands.end(), [&](const auto& c) { return (c.up - up).norm() < 1e-12; }));
    const Eigen::Vector3d rotated = estimateUpAxis(test::movedMesh(m, R), R * Eigen::Vector3d::UnitY());
    QVERIFY2((rotated - R * up).norm() < 1e-6, cls);
    ++checked;
  }
  QVERIFY(checked > 0);
}

// ------------------------------------------------------------------------ meshes with defects

void TestGeometry::defectMeshes_data() {
  QTest::addColumn<QString>("file");
  for (const char* f : {"degtri_sliding.off", "elephant-with-holes.off", "blobby_3cc.off", "3torus.off",
                        "cube_quad.off", "hedra_open.off", "tetra_intersected_by_triangle.off", "mesh_with_border.off",
                        "quads_to_stitch.off", "fold.off"})
    QTest::newRow(f) << QString(f);
}

void TestGeometry::defectMeshes() {
  // CGAL's demo meshes with real defects (degenerate triangles, holes, several components,
  // borders, self-intersections): every kernel runs and keeps its documented policy.
  QFETCH(QString, file);
  const auto path = test::cgalMeshes() / file.toStdString();
  if (!std::filesystem::exists(path)) QSKIP("CGAL demo meshes not unpacked into build/cgal-data");
  const Mesh m = readMesh(path);
  QVERIFY(m.numFaces() > 0);
  const auto sdf = computeShapeDiameter(m);
  std::size_t nan = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (std::isnan(sdf.values[f])) {
      ++nan;
      QVERIFY(std::isnan(sdf.normalized[f]));
      continue;
    }
    QVERIFY(sdf.values[f] > 0 && sdf.values[f] <= m.boundingDiagonal() * 1.0001);
    QVERIFY(sdf.normalized[f] >= 0 && sdf.normalized[f] <= 1);
  }
  QVERIFY(nan >= sdf.facesWithoutHit && nan <= sdf.facesWithoutHit + sdf.degenerateFaces);
  // Dual-graph geodesics: finite exactly on face 0's component.
  const Eigen::VectorXd d = faceGeodesicDistances(m, {0});
  const auto& comp = m.faceComponents();
  for (int f = 0; f < m.numFaces(); ++f) {
    QCOMPARE(bool(std::isfinite(d[f])), comp[f] == comp[0]);
    QVERIFY(d[f] >= 0);
  }
  // Heat method: non-negative, finite on face 0's vertices and wherever Dijkstra on edges is.
  const HeatGeodesicSolver heat(m);
  const int v0 = m.faces()(0, 0);
  const Eigen::VectorXd h = heat.distances({v0}), dv = vertexGeodesicDistances(m, {v0});
  for (int v = 0; v < m.numVertices(); ++v) {
    QVERIFY(!std::isnan(h[v]) && h[v] >= 0);
    if (std::isfinite(dv[v])) QVERIFY(std::isfinite(h[v]));
  }
  // Upright features.
  const UprightResult up = computeUpright(m);
  QVERIFY(!up.baseFaces.empty());
  for (int f = 0; f < m.numFaces(); ++f) {
    QVERIFY(std::isfinite(up.baseDistance[f]) && up.baseDistance[f] >= 0 && up.baseDistance[f] <= 1);
    QVERIFY(up.height[f] >= 0 && up.height[f] <= 1);
  }
}

// --------------------------------------------------------------------------------- co-alignment

namespace {
// A box with a bump: no mirror or rotation symmetry, so the alignment has one right answer.
Mesh bumpyBox() {
  Mesh bump = box(0.6, 0.6, 0.6, 2);
  Mesh::Vertices V = bump.vertices();
  for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) += Eigen::RowVector3d(1.0, 0.2, 0.3);
  return test::joinedMeshes(box(1, 2, 4, 4), Mesh(V, bump.faces()));
}
}  // namespace

void TestGeometry::coalignRecoversRotation() {
  const Mesh a = bumpyBox();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(2.5, Eigen::Vector3d(-1, 0.5, 0.2).normalized()).toRotationMatrix();
  // Rotated, translated and scaled copies (scale and position must not matter).
  Mesh::Vertices V1 = a.vertices(), V2 = a.vertices();
  for (Eigen::Index i = 0; i < V1.rows(); ++i) {
    V1.row(i) = (3.0 * R * V1.row(i).transpose() + Eigen::Vector3d(5, -2, 1)).transpose();
    V2.row(i) = (0.5 * R2 * V2.row(i).transpose()).transpose();
  }
  const Mesh b(V1, a.faces()), c(V2, a.faces());
  const CoalignResult res = coalignShapes({&a, &b, &c});
  QCOMPARE(res.rotation.size(), std::size_t(3));
  // Whatever the reference, R_i maps shape i's directions into the reference frame, so
  // R_b^T R_a must be R (a's directions into b's) and R_c^T R_a must be R2.
  const Eigen::Matrix3d ab = res.rotation[1].transpose() * res.rotation[0];
  const Eigen::Matrix3d ac = res.rotation[2].transpose() * res.rotation[0];
  QVERIFY2((ab - R).norm() < 0.05, qPrintable(QString::number((ab - R).norm())));
  QVERIFY2((ac - R2).norm() < 0.05, qPrintable(QString::number((ac - R2).norm())));
  for (int i = 0; i < 3; ++i) {
    QVERIFY((res.rotation[i] * res.rotation[i].transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-9);
    QVERIFY2(res.residual[i] < 0.1,
             qPrintable(QString::number(res.residual[i])));  // unit RMS radius: sampling noise only
  }
  QCOMPARE(res.pairCost(0, 0), 0.0);
  QCOMPARE(res.pairCost(0, 1), res.pairCost(1, 0));
  // Set-consistent up: whatever each shape's own guess, a's true up (z) comes back as R z on b.
  const std::vector<Eigen::Vector3d> ups =
      coalignedUpVectors(res, {Eigen::Vector3d::UnitZ(), R * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()});
  QVERIFY((ups[0] - Eigen::Vector3d::UnitZ()).norm() < 0.05);
  QVERIFY((ups[1] - R * Eigen::Vector3d::UnitZ()).norm() < 0.05);
  QVERIFY((ups[2] - R2 * Eigen::Vector3d::UnitZ()).norm() < 0.05);  // outvoted 2:1
}

void TestGeometry::coalignIsDeterministicAndThreadIndependent() {
  const Mesh a = bumpyBox();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.2, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Mesh b = test::movedMesh(a, R);
  CoalignOptions par, ser;
  ser.parallel = false;
  const CoalignResult x = coalignShapes({&a, &b}, par), y = coalignShapes({&a, &b}, ser);
  QCOMPARE(x.reference, y.reference);
  for (int i = 0; i < 2; ++i) QCOMPARE((x.rotation[i] - y.rotation[i]).norm(), 0.0);
  CoalignOptions other;
  other.seed = 7;  // another sample pattern: same answer up to sampling noise
  const CoalignResult z = coalignShapes({&a, &b}, other);
  QVERIFY((z.rotation[1].transpose() * z.rotation[0] - x.rotation[1].transpose() * x.rotation[0]).norm() < 0.05);
}

void TestGeometry::coalignedFacePositionsAgree() {
  // A rotated, translated and scaled copy: after the alignment every face sits where the original's
  // does (up to the alignment's sampling noise), and each shape is centred with unit RMS radius.
  const Mesh a = bumpyBox();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(2, -1, 1).normalized()).toRotationMatrix();
  Mesh::Vertices V = a.vertices();
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    V.row(i) = (2.5 * R * V.row(i).transpose() + Eigen::Vector3d(-3, 4, 2)).transpose();
  const Mesh b(V, a.faces());
  const CoalignResult al = coalignShapes({&a, &b});
  const std::vector<Eigen::MatrixXd> p = coalignedFacePositions({&a, &b}, al);
  QCOMPARE(p.size(), std::size_t(2));
  QCOMPARE(p[0].rows(), Eigen::Index(a.numFaces()));
  QCOMPARE(p[0].cols(), Eigen::Index(3));
  double worst = 0.0;
  for (int f = 0; f < a.numFaces(); ++f) worst = std::max(worst, (p[0].row(f) - p[1].row(f)).norm());
  QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
  for (int i = 0; i < 2; ++i) {
    const Mesh& m = i == 0 ? a : b;
    const Eigen::VectorXd w = m.faceAreas() / m.faceAreas().sum();
    const Eigen::RowVector3d mean = w.transpose() * p[i];
    QVERIFY2(mean.norm() < 1e-9, qPrintable(QString::number(mean.norm())));
    QVERIFY(std::abs(w.dot(p[i].rowwise().squaredNorm()) - 1.0) < 1e-9);
  }
  // Bad input: one mesh for two rotations; a mesh without area.
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignedFacePositions({&a}, al));
  Mesh::Vertices flat = a.vertices();
  flat.setZero();
  const Mesh z(flat, a.faces());
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignedFacePositions({&a, &z}, al));
}

void TestGeometry::coalignedUpVote() {
  // Identity alignment, 5 shapes: 3 say +y (one a little off), 2 say +x. The mode wins; a mean
  // would give a diagonal.
  CoalignResult r;
  r.rotation.assign(5, Eigen::Matrix3d::Identity());
  r.residual.assign(5, 0.0);
  r.pairCost = Eigen::MatrixXd::Zero(5, 5);
  std::vector<Eigen::Vector3d> own = {Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.1, 1, 0).normalized(),
                                      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
  std::vector<Eigen::Vector3d> ups = coalignedUpVectors(r, own);
  for (const auto& u : ups) QVERIFY(u.y() > 0.99);
  // A shape rotated by Q gets the up back in its own frame.
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.rotation[4] = Q;
  own[4] = Q.transpose() * Eigen::Vector3d::UnitX();
  ups = coalignedUpVectors(r, own);
  QVERIFY((ups[4] - Q.transpose() * ups[0]).norm() < 1e-12);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignedUpVectors(r, {Eigen::Vector3d::UnitY()}));
  QCOMPARE(snapToAxis(Eigen::Vector3d(0.3, -0.9, 0.2)), Eigen::Vector3d(0, -1, 0));
  QCOMPARE(snapToAxis(Eigen::Vector3d(0.5, 0.5, 0.1)), Eigen::Vector3d(1, 0, 0));  // tie: lowest index
}

void TestGeometry::coalignBadInput() {
  const Mesh a = bumpyBox();
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignShapes({}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignShapes({&a, nullptr}));
  const Mesh empty(Mesh::Vertices(0, 3), Mesh::Faces(0, 3));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignShapes({&a, &empty}));
  Mesh::Vertices flat(3, 3);
  flat << 0, 0, 0, 1, 1, 1, 2, 2, 2;  // one zero-area face
  Mesh::Faces f(1, 3);
  f << 0, 1, 2;
  const Mesh degenerate(flat, f);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignShapes({&a, &degenerate}));
  CoalignOptions bad;
  bad.samples = 3;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, coalignShapes({&a}, bad));
  // One shape: its own frame, identity.
  const CoalignResult one = coalignShapes({&a});
  QCOMPARE(one.reference, 0);
  QCOMPARE((one.rotation[0] - Eigen::Matrix3d::Identity()).norm(), 0.0);
}

// The home view looks down -z unless the surface seen from there is under 10% of the best side's:
// a box's projected areas are analytic (two faces of each pair count, both sides).
void TestGeometry::homeViewAvoidsEdgeOn_data() {
  QTest::addColumn<double>("sx");
  QTest::addColumn<double>("sy");
  QTest::addColumn<double>("sz");
  QTest::addColumn<int>("axis");
  QTest::newRow("cube") << 1.0 << 1.0 << 1.0 << 2;
  QTest::newRow("slab in xy (seen face-on)") << 1.0 << 1.0 << 0.001 << 2;
  QTest::newRow("slab in xz (edge-on from z)") << 1.0 << 0.001 << 1.0 << 1;
  QTest::newRow("slab in yz (edge-on from z)") << 0.001 << 1.0 << 1.0 << 0;
  QTest::newRow("rod along z (end-on)") << 0.01 << 0.01 << 1.0 << 0;
  QTest::newRow("z view 5% of the y view") << 1.0 << 0.05 << 1.0 << 1;  // P_z = 0.1, P_y = 2
  QTest::newRow("z view 20% of the y view") << 1.0 << 0.2 << 1.0 << 2;  // P_z = 0.4 >= 0.1 * 2
}

void TestGeometry::homeViewAvoidsEdgeOn() {
  QFETCH(double, sx);
  QFETCH(double, sy);
  QFETCH(double, sz);
  QFETCH(int, axis);
  const AxisView v = homeAxisView(box(sx, sy, sz, 2));
  QCOMPARE(v.axis, axis);
  QCOMPARE(std::abs(v.direction[axis]), 1.0);
  QCOMPARE(v.direction.norm(), 1.0);
  QCOMPARE(v.up.norm(), 1.0);
  QCOMPARE(v.direction.dot(v.up), 0.0);
  // +x stays to the right whenever x is not the view axis (right = direction x up).
  if (axis != 0) QCOMPARE(v.direction.cross(v.up), Eigen::Vector3d(1, 0, 0));
  // A mesh without faces keeps the default.
  QCOMPARE(homeAxisView(Mesh()).axis, 2);
}

// View > Look from: each side's camera stands on the named side of the file's axes (position =
// -direction), with the screen's right (direction x up) as a CAD tool shows it.
void TestGeometry::axisViewsAreTheSixSides_data() {
  QTest::addColumn<int>("side");
  QTest::addColumn<Eigen::Vector3d>("camera");
  QTest::addColumn<Eigen::Vector3d>("right");
  QTest::addColumn<Eigen::Vector3d>("up");
  QTest::newRow("front") << int(AxisSide::Front) << Eigen::Vector3d(0, 0, 1) << Eigen::Vector3d(1, 0, 0)
                         << Eigen::Vector3d(0, 1, 0);
  QTest::newRow("back") << int(AxisSide::Back) << Eigen::Vector3d(0, 0, -1) << Eigen::Vector3d(-1, 0, 0)
                        << Eigen::Vector3d(0, 1, 0);
  QTest::newRow("right") << int(AxisSide::Right) << Eigen::Vector3d(1, 0, 0) << Eigen::Vector3d(0, 0, -1)
                         << Eigen::Vector3d(0, 1, 0);
  QTest::newRow("left") << int(AxisSide::Left) << Eigen::Vector3d(-1, 0, 0) << Eigen::Vector3d(0, 0, 1)
                        << Eigen::Vector3d(0, 1, 0);
  QTest::newRow("top") << int(AxisSide::Top) << Eigen::Vector3d(0, 1, 0) << Eigen::Vector3d(1, 0, 0)
                       << Eigen::Vector3d(0, 0, -1);
  QTest::newRow("bottom") << int(AxisSide::Bottom) << Eigen::Vector3d(0, -1, 0) << Eigen::Vector3d(1, 0, 0)
                          << Eigen::Vector3d(0, 0, 1);
}

void TestGeometry::axisViewsAreTheSixSides() {
  QFETCH(int, side);
  QFETCH(Eigen::Vector3d, camera);
  QFETCH(Eigen::Vector3d, right);
  QFETCH(Eigen::Vector3d, up);
  const AxisView v = axisView(static_cast<AxisSide>(side));
  QCOMPARE(-v.direction, camera);
  QCOMPARE(v.up, up);
  QCOMPARE(v.direction.cross(v.up), right);
  QCOMPARE(std::abs(v.direction[v.axis]), 1.0);
  // Front is the home view of a mesh seen well from the file's front (a cube), and the edge-on
  // fallbacks are the Right and Top views.
  const AxisView home = homeAxisView(box(1, 1, 1, 2));
  if (side == int(AxisSide::Front)) QVERIFY(home.direction == v.direction && home.up == v.up && home.axis == v.axis);
  const AxisView fromTop = homeAxisView(box(1, 0.001, 1, 2));
  if (side == int(AxisSide::Top)) QVERIFY(fromTop.direction == v.direction && fromTop.up == v.up);
}

// A box's top faces are seen from above (looking down -y, up the z axis), one face of the x = 2 wall
// from +x with +y up; the box holds the faces and is at least minExtent x the diagonal wide; the whole
// closed box (normals cancel) is seen from the front; bad input.
void TestGeometry::facesViewLooksAtTheFacesFromOutside() {
  const Mesh m = box(2.0, 1.0, 3.0, 2);
  std::vector<int> top, wall;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (std::abs(m.faceCentroids()(f, 1) - 1.0) < 1e-12) top.push_back(f);
    if (std::abs(m.faceCentroids()(f, 0) - 2.0) < 1e-12 && wall.empty()) wall.push_back(f);
  }
  QVERIFY(!top.empty() && wall.size() == 1);
  const FacesView t = facesView(m, top);
  QVERIFY((t.direction - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
  QVERIFY((t.up - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
  QVERIFY(std::abs(t.boxMin.y() - (1.0 - 0.025 * m.boundingDiagonal())) < 1e-12);  // a flat patch, grown
  QVERIFY(std::abs(t.boxMin.x()) < 1e-12 && std::abs(t.boxMax.z() - 3.0) < 1e-12);
  const FacesView w = facesView(m, wall, 0.2);
  QVERIFY((w.direction - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);
  QVERIFY((w.up - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
  QVERIFY(((w.boxMax - w.boxMin).array() >= 0.2 * m.boundingDiagonal() - 1e-12).all());
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p = m.vertex(m.faces()(wall[0], k));
    QVERIFY((p.array() >= w.boxMin.array() - 1e-12).all() && (p.array() <= w.boxMax.array() + 1e-12).all());
  }
  std::vector<int> all(static_cast<std::size_t>(m.numFaces()));
  std::iota(all.begin(), all.end(), 0);
  const FacesView a = facesView(m, all);
  QCOMPARE(a.direction, Eigen::Vector3d(0, 0, -1));
  QVERIFY((a.boxMin - m.boundsMin()).norm() < 1e-12 && (a.boxMax - m.boundsMax()).norm() < 1e-12);
  QVERIFY_THROWS_EXCEPTION(InvalidInput, facesView(m, {}));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, facesView(m, {m.numFaces()}));
}

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_geometry.moc"
