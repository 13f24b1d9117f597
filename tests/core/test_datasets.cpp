// Real data sets through the readers: every mesh of Debian's CGAL demo data (many with defects)
// loads or fails cleanly, with the triangle count checked by an independent counter, and all
// 240 labelled benchmark meshes load with labels that partition their faces; the CGAL meshes as one
// co-segmentation set complete with every shape used or skipped with its reason.
#include <QElapsedTimer>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/coseg/coseg.h"
#include "methods/coseg/coseg_output.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

// Independent triangle count of an OFF file, written without TextScanner: strip comments, drop
// blank lines, read the counts after the keyword (same line, glued, or next line), skip the
// vertex lines, then sum (k - 2) over the first number of each face line. -1 when the file does
// not look like OFF to this simple counter.
long long countOffTriangles(const std::string& data) {
  std::vector<std::string> lines;
  std::istringstream in(data);
  for (std::string l; std::getline(in, l);) {
    if (const auto h = l.find('#'); h != std::string::npos) l.erase(h);
    if (l.find_first_not_of(" \t\r") == std::string::npos) continue;
    lines.push_back(l);
  }
  if (lines.empty()) return -1;
  std::string head = lines[0];
  const auto off = head.find("OFF");
  if (off == std::string::npos) return -1;
  std::istringstream counts(head.substr(off + 3));
  std::size_t next = 1;
  long long nv = -1, nf = -1;
  if (!(counts >> nv >> nf)) {
    if (lines.size() < 2) return -1;
    std::istringstream c2(lines[1]);
    if (!(c2 >> nv >> nf)) return -1;
    next = 2;
  }
  if (nv < 0 || nf < 0 || next + static_cast<std::size_t>(nv) + static_cast<std::size_t>(nf) > lines.size()) return -1;
  long long triangles = 0;
  for (long long f = 0; f < nf; ++f) {
    std::istringstream fl(lines[next + static_cast<std::size_t>(nv + f)]);
    long long k = 0;
    if (!(fl >> k) || k < 3) return -1;
    triangles += k - 2;
  }
  return triangles;
}

// Triangle count of an STL file: the binary header count, or the number of "facet" keywords.
long long countStlTriangles(const std::string& data) {
  if (data.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    if (84 + 50ull * n == data.size()) return n;
  }
  long long count = 0;
  std::istringstream in(data);
  for (std::string w; in >> w;) count += w == "facet";
  return count;
}

// Triangle count of a PLY file whose faces are triangles only is its face count; for polygons
// we would need to decode the body, so those return -1 (counted by the OFF path instead).
long long countPlyFaces(const std::string& data) {
  std::istringstream in(data.substr(0, std::min<std::size_t>(data.size(), 4096)));
  for (std::string l; std::getline(in, l);) {
    std::istringstream w(l);
    std::string a, b;
    long long n = -1;
    if (w >> a >> b >> n && a == "element" && b == "face") return n;
    if (l.rfind("end_header", 0) == 0) break;
  }
  return -1;
}

}  // namespace

class TestDatasets : public QObject {
  Q_OBJECT

 private slots:
  void cgalDemoMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const fs::path dir = test::cgalMeshes();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    QVERIFY2(files.size() >= 100, "expected the ~143 meshes of libcgal-demo");
    int loaded = 0, failed = 0, checked = 0, unchecked = 0, skipped = 0;
    long long totalFaces = 0;
    for (const fs::path& p : files) {
      MeshFormat format;
      try {
        format = meshFormatFromPath(p);
      } catch (const IoError&) {
        ++skipped;  // not a mesh file (e.g. a README)
        continue;
      }
      const std::string data = readFileToString(p);
      try {
        const MeshFile m = readMeshFile(p);
        ++loaded;
        totalFaces += m.mesh.numFaces();
        long long expected = -1;
        if (format == MeshFormat::Off)
          expected = countOffTriangles(data);
        else if (format == MeshFormat::Stl)
          expected = countStlTriangles(data);
        else if (format == MeshFormat::Ply && m.mesh.numPolygons() == m.mesh.numFaces())
          expected = countPlyFaces(data);
        if (expected >= 0) {
          ++checked;
          QVERIFY2(m.mesh.numFaces() == expected, qPrintable(QString("%1: %2 triangles read, independent count %3")
                                                                 .arg(QString::fromStdString(p.filename().string()))
                                                                 .arg(m.mesh.numFaces())
                                                                 .arg(expected)));
        } else {
          ++unchecked;
          qInfo() << "no independent count for" << p.filename().c_str();
        }
        QVERIFY(m.mesh.vertices().allFinite());
      } catch (const IoError& e) {
        ++failed;
        const QString what = QString::fromStdString(e.what());
        QVERIFY2(what.contains(QString::fromStdString(p.filename().string())), qPrintable(what));
        qInfo() << "rejected:" << what;
      }
    }
    qInfo() << loaded << "loaded," << failed << "rejected with IoError," << checked << "counts checked," << unchecked
            << "unchecked," << skipped << "non-mesh files;" << totalFaces << "triangles";
    QVERIFY(loaded >= 100);
    QVERIFY(checked >= 100);
  }

  void everyCgalDemoMeshAsOneCosegSet() {
    // The CGAL demo meshes as one co-segmentation set: not one family, so no accuracy, but every defect of
    // the field's data at once (components, holes, non-manifold edges, degenerate and sliver faces, quads,
    // a PLY without faces, three files named "sphere") through all five stages. The run completes, and
    // every shape is either used, with a label of [0, numLabels) on every face, or skipped with its reason.
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    ShapeSetOptions so;
    so.loadLabels = false;
    const ShapeSet set = loadShapeSet(test::cgalMeshes(), so);
    QVERIFY2(set.shapes.size() >= 100, "expected the ~143 meshes of libcgal-demo");
    CosegOptions o;
    o.numLabels = 3;
    o.descriptors.sdf.raysPerFace = 8;
    const CosegResult r = cosegment(cosegInputs(set), o);
    QCOMPARE(r.shapes.size(), set.shapes.size());
    QCOMPARE(r.numLabels, 3);
    int used = 0, noFaces = 0, sameName = 0;
    for (std::size_t i = 0; i < r.shapes.size(); ++i) {
      const CosegShapeResult& s = r.shapes[i];
      const ShapeEntry& e = set.shapes[i];
      QCOMPARE(s.name, e.name);
      if (!e.loaded) {
        QVERIFY2(!s.used && s.status.find(e.error) != std::string::npos, (s.name + ": " + s.status).c_str());
        sameName += e.error.find("have the same name") != std::string::npos;
        continue;
      }
      if (!s.used) {
        QVERIFY2(!e.mesh.hasSurface() && s.status.find("no faces") != std::string::npos,
                 (s.name + ": " + s.status).c_str());
        ++noFaces;
        continue;
      }
      ++used;
      QCOMPARE(s.initialLabels.size(), std::size_t(e.mesh.numFaces()));
      QCOMPARE(s.refinedLabels.size(), std::size_t(e.mesh.numFaces()));
      for (std::size_t f = 0; f < s.refinedLabels.size(); ++f) {
        QVERIFY(s.initialLabels[f] >= 0 && s.initialLabels[f] < r.numLabels);
        QVERIFY(s.refinedLabels[f] >= 0 && s.refinedLabels[f] < r.numLabels);
      }
      QVERIFY2(std::isfinite(s.refinedEnergy), s.name.c_str());
    }
    qInfo() << used << "used," << noFaces << "without faces," << sameName << "sharing a name, of" << r.shapes.size();
    QCOMPARE(used + noFaces + sameName, static_cast<int>(r.shapes.size()));  // no other reason to skip one
    QVERIFY(used >= 130);
  }

  void labeledDbAll() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const fs::path root = test::sharedData() / "labeledDb";
    int meshes = 0;
    for (const auto& cls : fs::directory_iterator(root)) {
      if (!cls.is_directory()) continue;
      for (const auto& e : fs::directory_iterator(cls.path())) {
        if (e.path().extension() != ".off") continue;
        const Mesh mesh = readMesh(e.path());
        const fs::path labelsPath = e.path().parent_path() / (e.path().stem().string() + "_labels.txt");
        const Labeling labels = readLabels(labelsPath, mesh);
        QCOMPARE(labels.faceLabels.size(), static_cast<std::size_t>(mesh.numFaces()));
        // readLabels rejects a face listed twice; here every face must be listed once.
        const auto unlabelled = std::count(labels.faceLabels.begin(), labels.faceLabels.end(), kUnlabelled);
        QVERIFY2(unlabelled == 0, qPrintable(QString("%1: %2 faces unlabelled").arg(e.path().c_str()).arg(unlabelled)));
        QVERIFY(labels.numLabels() >= 1);               // two Cup shapes are one part only
        QCOMPARE(mesh.numPolygons(), mesh.numFaces());  // triangle files: face i == file face i
        ++meshes;
      }
    }
    QCOMPARE(meshes, 240);
  }
};

QTEST_GUILESS_MAIN(TestDatasets)
#include "test_datasets.moc"
