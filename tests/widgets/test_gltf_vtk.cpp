// The glTF files PartScope writes, read by another program's reader: VTK's vtkGLTFReader (its own
// glTF loader, not tinygltf). The chair of examples/ with its labels, as .glb and as .gltf: one
// primitive per label, every triangle there once, the positions where they were.
#include <vtkCellArray.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QTemporaryDir>
#include <QtTest>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"

using namespace partscope;
namespace fs = std::filesystem;

class TestGltfVtk : public QObject {
  Q_OBJECT

 private slots:
  void vtkReadsWhatWeWrite_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("glb") << "46.glb";
    QTest::newRow("gltf") << "46.gltf";
  }
  void vtkReadsWhatWeWrite() {
    QFETCH(QString, file);
    const fs::path mesh = fs::path(PARTSCOPE_EXAMPLES) / "glasses" / "46.off";
    const MeshFile in = readMeshFile(mesh);
    const Labeling labels = readLabels(*findLabelFile(mesh), in.mesh);
    QVERIFY(labels.numLabels() >= 2);
    QTemporaryDir tmp;
    const fs::path out = fs::path(tmp.path().toStdString()) / file.toStdString();
    MeshWriteOptions o;
    o.faceLabels = &labels.faceLabels;
    o.labelNames = &labels.names;
    writeMesh(out, in.mesh, o);

    vtkNew<vtkGLTFReader> reader;
    reader->SetFileName(out.c_str());
    reader->Update();
    vtkMultiBlockDataSet* scene = reader->GetOutput();
    QVERIFY(scene);
    int primitives = 0;
    vtkIdType triangles = 0;
    std::vector<vtkIdType> perPrimitive;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(scene->NewTreeIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
      auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (!poly) continue;
      ++primitives;
      perPrimitive.push_back(poly->GetNumberOfPolys());
      triangles += poly->GetNumberOfPolys();
      double b[6];
      poly->GetBounds(b);
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], b[2 * c]), hi[c] = std::max(hi[c], b[2 * c + 1]);
    }
    // One primitive per label with faces (this shape has no unlabelled face), each with its faces.
    std::vector<vtkIdType> counts(static_cast<std::size_t>(labels.numLabels()), 0), expected;
    for (int l : labels.faceLabels) {
      QVERIFY(l >= 0);
      ++counts[static_cast<std::size_t>(l)];
    }
    for (vtkIdType count : counts)
      if (count > 0) expected.push_back(count);
    QCOMPARE(primitives, static_cast<int>(expected.size()));
    QCOMPARE(perPrimitive, expected);
    QCOMPARE(triangles, static_cast<vtkIdType>(in.mesh.numFaces()));
    const Eigen::Vector3d vlo = in.mesh.vertices().colwise().minCoeff(), vhi = in.mesh.vertices().colwise().maxCoeff();
    for (int c = 0; c < 3; ++c) {
      QVERIFY(std::abs(lo[c] - vlo[c]) < 1e-6);
      QVERIFY(std::abs(hi[c] - vhi[c]) < 1e-6);
    }
  }
};

QTEST_GUILESS_MAIN(TestGltfVtk)
#include "test_gltf_vtk.moc"
