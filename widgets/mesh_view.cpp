#include "mesh_view.h"

#include "geometry/mirror.h"
#include "geometry/view_direction.h"
#include "mesh/decimation.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkHardwareSelector.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace partscope::widgets {

namespace {

// An actor for lines over the mesh's faces (label boundaries, the cut path): unlit, not pickable, hidden until
// used, drawn slightly in front so it does not z-fight with the faces it runs along.
vtkSmartPointer<vtkActor> lineActor(vtkPolyData* poly, const std::array<double, 3>& colour, double width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0, -4);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->SetPickable(false);
  actor->SetVisibility(false);
  return actor;
}
constexpr Rgb kUnlabelledColour{200, 200, 200};

// VTK copy of a core mesh: float points, one triangle cell per face in face order (cell i == face i,
// so picking returns core face ids). GUI thread; VTK objects never cross threads.
vtkSmartPointer<vtkPolyData> toPolyData(const Mesh& mesh) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  const int nv = mesh.numVertices(), nf = mesh.numFaces();
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(nv);
  float* p = coords->GetPointer(0);
  const auto& V = mesh.vertices();
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) p[3 * v + k] = static_cast<float>(V(v, k));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(nf + 1);
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  conn->SetNumberOfTuples(3 * static_cast<vtkIdType>(nf));
  const auto& F = mesh.faces();
  for (int f = 0; f < nf; ++f) {
    offsets->SetValue(f, 3 * static_cast<vtkIdType>(f));
    for (int k = 0; k < 3; ++k) conn->SetValue(3 * static_cast<vtkIdType>(f) + k, F(f, k));
  }
  offsets->SetValue(nf, 3 * static_cast<vtkIdType>(nf));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}
}  // namespace

MeshView::MeshView(QWidget* parent) : VtkViewport(parent) {
  m_poly = vtkSmartPointer<vtkPolyData>::New();
  m_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  m_mapper->SetInputData(m_poly);
  m_mapper->SetScalarModeToUseCellData();
  m_mapper->SetColorModeToDirectScalars();
  m_actor = vtkSmartPointer<vtkActor>::New();
  m_actor->SetMapper(m_mapper);
  m_actor->GetProperty()->SetInterpolationToFlat();
  m_actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
  m_actor->GetProperty()->SetColor(0.85, 0.85, 0.85);
  m_actor->GetProperty()->SetAmbient(0.15);
  m_actor->GetProperty()->SetDiffuse(0.85);
  m_actor->SetVisibility(false);
  renderer()->AddActor(m_actor);

  m_labelColours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  m_labelColours->SetName("label colours");
  m_labelColours->SetNumberOfComponents(3);

  m_lut = vtkSmartPointer<vtkLookupTable>::New();
  m_lut->SetHueRange(0.667, 0.0);  // blue -> red
  m_lut->SetNanColor(0.6, 0.6, 0.6, 1.0);
  m_lut->Build();
  m_scalarBar = vtkSmartPointer<vtkScalarBarActor>::New();
  m_scalarBar->SetLookupTable(m_lut);
  m_scalarBar->SetNumberOfLabels(5);
  m_scalarBar->SetMaximumWidthInPixels(90);
  m_scalarBar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  m_scalarBar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  m_scalarBar->SetPickable(false);
  m_scalarBar->SetVisibility(false);
  renderer()->AddActor2D(m_scalarBar);

  m_boundaryPoly = vtkSmartPointer<vtkPolyData>::New();
  m_boundaryActor = lineActor(m_boundaryPoly, {0.05, 0.05, 0.05}, 2.0);
  renderer()->AddActor(m_boundaryActor);
  m_cutPathPoly = vtkSmartPointer<vtkPolyData>::New();
  m_cutPathActor = lineActor(m_cutPathPoly, {1.0, 0.45, 0.0}, 4.0);
  m_cutPathActor->GetProperty()->SetPointSize(10.0);
  renderer()->AddActor(m_cutPathActor);
  m_segmentBorderPoly = vtkSmartPointer<vtkPolyData>::New();
  m_segmentBorderActor = lineActor(m_segmentBorderPoly, {0.1, 0.45, 1.0}, 1.5);
  m_segmentBorderActor->SetVisibility(false);
  renderer()->AddActor(m_segmentBorderActor);

  m_planeActor = vtkSmartPointer<vtkActor>::New();
  auto planeMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  planeMapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  m_planeActor->SetMapper(planeMapper);
  m_planeActor->GetProperty()->SetColor(0.25, 0.55, 0.95);
  m_planeActor->GetProperty()->SetOpacity(0.22);
  m_planeActor->GetProperty()->EdgeVisibilityOn();
  m_planeActor->GetProperty()->SetEdgeColor(0.1, 0.3, 0.75);
  m_planeActor->GetProperty()->LightingOff();
  m_planeActor->SetPickable(false);
  m_planeActor->SetVisibility(false);
  renderer()->AddActor(m_planeActor);

  m_prefetchTimer = new QTimer(this);
  m_prefetchTimer->setSingleShot(true);
  m_prefetchTimer->setInterval(300);
  connect(m_prefetchTimer, &QTimer::timeout, this, [this] {
    if (m_prefetch && isVisible() && (QApplication::mouseButtons() == Qt::NoButton)) ensureIdBuffer();
  });
  connect(this, &VtkViewport::viewChanged, this, [this] {
    if (m_prefetch) m_prefetchTimer->start();
  });

  // Interaction proxy: its own mapper/actor (each keeps its GPU buffers), the same property.
  m_lodColours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  m_lodColours->SetName("label colours (LOD)");
  m_lodColours->SetNumberOfComponents(3);
  m_lodMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  m_lodMapper->SetScalarModeToUseCellData();
  m_lodMapper->SetColorModeToDirectScalars();
  m_lodActor = vtkSmartPointer<vtkActor>::New();
  m_lodActor->SetMapper(m_lodMapper);
  m_lodActor->SetProperty(m_actor->GetProperty());
  m_lodActor->SetPickable(false);
  m_lodActor->SetVisibility(false);
  renderer()->AddActor(m_lodActor);
  m_lodEndTimer = new QTimer(this);
  m_lodEndTimer->setSingleShot(true);
  m_lodEndTimer->setInterval(150);
  connect(m_lodEndTimer, &QTimer::timeout, this, [this] { setInteracting(false, true); });

  m_selector = vtkSmartPointer<vtkHardwareSelector>::New();
  m_selector->SetRenderer(renderer());
  m_selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
}

MeshView::~MeshView() = default;

void MeshView::setPrefetchPicking(bool on) {
  m_prefetch = on;
  if (on) m_prefetchTimer->start();
}

void MeshView::setMesh(std::shared_ptr<const Mesh> mesh) {
  m_mesh = std::move(mesh);
  m_haveNormals = false;
  const int nf = m_mesh ? m_mesh->numFaces() : 0;
  m_poly = m_mesh ? toPolyData(*m_mesh) : vtkSmartPointer<vtkPolyData>::New();
  m_hiddenLabels.clear();
  m_faceHidden.assign(static_cast<std::size_t>(nf), 0);
  m_hiddenCount = 0;
  // Interaction proxy for big meshes (see setLodFaces).
  setInteracting(false, true);
  m_lodSource.clear();
  m_lodPoly = nullptr;
  m_lodScalars = nullptr;
  m_lodBuildMs = 0.0;
  if (m_mesh && m_lodThreshold > 0 && nf > m_lodThreshold) {
    QElapsedTimer timer;
    timer.start();
    ClusterDecimation lod = decimateByVertexClustering(*m_mesh, std::max(4, m_lodTarget));
    m_lodSource = std::move(lod.sourceFace);
    m_lodPoly = toPolyData(lod.mesh);
    m_lodColours->SetNumberOfTuples(static_cast<vtkIdType>(m_lodSource.size()));
    m_lodMapper->SetInputData(m_lodPoly);
    m_lodColoursStale = true;
    m_lodBuildMs = timer.nsecsElapsed() / 1e6;
  }
  m_labelColours->SetNumberOfTuples(nf);
  m_faceLabels.assign(static_cast<std::size_t>(nf), kUnlabelled);
  for (int f = 0; f < nf; ++f) m_labelColours->SetTypedTuple(f, kUnlabelledColour.data());
  m_scalars = nullptr;
  m_mapper->SetInputData(m_poly);
  m_planeActor->SetVisibility(false);  // a mirror plane and a cut path belong to the previous mesh
  m_cutPathActor->SetVisibility(false);
  m_cutPathVertices = 0;
  m_segmentBorderActor->SetVisibility(false);
  m_segmentBorderEdges = 0;
  m_actor->SetVisibility(m_mesh != nullptr);
  applyMode();
  rebuildBoundaries();
  m_idValid = false;
  // The file's front unless that would show the mesh edge-on (core/geometry/view_direction.h).
  const AxisView home = m_mesh ? homeAxisView(*m_mesh) : AxisView{};
  setHomeView({home.direction.x(), home.direction.y(), home.direction.z()}, {home.up.x(), home.up.y(), home.up.z()});
  resetView();
}

Rgb MeshView::colourFor(int label, const std::vector<Rgb>& palette) const {
  if (label < 0 || label >= static_cast<int>(palette.size())) return kUnlabelledColour;
  return palette[static_cast<std::size_t>(label)];
}

void MeshView::setLabels(const std::vector<int>& faceLabels, const std::vector<Rgb>& palette,
                         const std::vector<char>& hiddenLabels) {
  m_hiddenLabels = hiddenLabels;
  setLabels(faceLabels, palette);
}

void MeshView::setLabels(const std::vector<int>& faceLabels, const std::vector<Rgb>& palette) {
  if (!m_mesh || faceLabels.size() != static_cast<std::size_t>(m_mesh->numFaces())) return;
  m_faceLabels = faceLabels;
  m_palette = palette;
  unsigned char* c = m_labelColours->GetPointer(0);
  for (std::size_t f = 0; f < faceLabels.size(); ++f) {
    const Rgb col = colourFor(faceLabels[f], palette);
    std::copy(col.begin(), col.end(), c + 3 * f);
  }
  m_labelColours->Modified();
  m_lodColoursStale = true;
  refreshHidden(nullptr);
  if (m_showBoundaries) rebuildBoundaries();
  update();
}

void MeshView::updateFaceLabels(const std::vector<int>& faces, const std::vector<int>& faceLabels,
                                const std::vector<Rgb>& palette) {
  if (!m_mesh || faceLabels.size() != static_cast<std::size_t>(m_mesh->numFaces())) return;
  m_palette = palette;
  unsigned char* c = m_labelColours->GetPointer(0);
  for (int f : faces) {
    if (f < 0 || f >= m_mesh->numFaces()) continue;
    m_faceLabels[static_cast<std::size_t>(f)] = faceLabels[static_cast<std::size_t>(f)];
    const Rgb col = colourFor(faceLabels[static_cast<std::size_t>(f)], palette);
    std::copy(col.begin(), col.end(), c + 3 * f);
  }
  m_labelColours->Modified();
  m_lodColoursStale = true;
  refreshHidden(&faces);
  if (m_showBoundaries) rebuildBoundaries();
  update();
}

void MeshView::setHiddenLabels(const std::vector<char>& hidden) {
  m_hiddenLabels = hidden;
  if (!refreshHidden(nullptr)) return;  // the same faces hidden as before
  if (m_showBoundaries) rebuildBoundaries();
  update();
}

bool MeshView::refreshHidden(const std::vector<int>* faces) {
  if (!m_mesh) return false;
  const int nf = m_mesh->numFaces();
  if (m_faceHidden.size() != static_cast<std::size_t>(nf)) m_faceHidden.assign(static_cast<std::size_t>(nf), 0);
  if (m_hiddenCount == 0 && std::none_of(m_hiddenLabels.begin(), m_hiddenLabels.end(), [](char h) { return h; }))
    return false;  // nothing hidden before or after: the common case costs nothing
  vtkCellArray* cells = m_poly->GetPolys();
  bool changed = false;
  auto visit = [&](int f) {
    if (f < 0 || f >= nf) return;
    const int l = m_faceLabels[static_cast<std::size_t>(f)];
    const char hide =
        l >= 0 && static_cast<std::size_t>(l) < m_hiddenLabels.size() && m_hiddenLabels[static_cast<std::size_t>(l)];
    char& was = m_faceHidden[static_cast<std::size_t>(f)];
    if (hide == was) return;
    was = hide;
    m_hiddenCount += hide ? 1 : -1;
    // A hidden face's triangle collapses to its first corner: no fragment, so never drawn or picked.
    const auto& F = m_mesh->faces();
    const vtkIdType ids[3] = {F(f, 0), hide ? F(f, 0) : F(f, 1), hide ? F(f, 0) : F(f, 2)};
    cells->ReplaceCellAtId(f, 3, ids);
    changed = true;
  };
  if (faces)
    for (int f : *faces) visit(f);
  else
    for (int f = 0; f < nf; ++f) visit(f);
  if (!changed) return false;
  cells->Modified();
  m_poly->Modified();
  m_idValid = false;
  if (m_hiddenCount > 0) setInteracting(false, true);
  return true;
}

void MeshView::setFaceScalars(const std::vector<double>& values, const QString& title) {
  if (!m_mesh || values.size() != static_cast<std::size_t>(m_mesh->numFaces())) return;
  m_scalars = vtkSmartPointer<vtkDoubleArray>::New();
  m_scalars->SetName("face scalar");
  m_scalars->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t f = 0; f < values.size(); ++f) {
    m_scalars->SetValue(static_cast<vtkIdType>(f), values[f]);
    if (std::isfinite(values[f])) {
      lo = std::min(lo, values[f]);
      hi = std::max(hi, values[f]);
    }
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  if (lo == hi) hi = lo + 1.0;
  if (m_lodPoly) {
    m_lodScalars = vtkSmartPointer<vtkDoubleArray>::New();
    m_lodScalars->SetName("face scalar (LOD)");
    m_lodScalars->SetNumberOfTuples(static_cast<vtkIdType>(m_lodSource.size()));
    for (std::size_t k = 0; k < m_lodSource.size(); ++k)
      m_lodScalars->SetValue(static_cast<vtkIdType>(k), values[static_cast<std::size_t>(m_lodSource[k])]);
  }
  m_lut->SetTableRange(lo, hi);
  m_lut->Build();
  m_scalarBar->SetTitle(title.toUtf8().constData());
  applyMode();
  update();
}

void MeshView::applyMode() {
  // The same colouring on the full mesh and on the interaction proxy.
  struct Target {
    vtkPolyData* poly;
    vtkPolyDataMapper* mapper;
    vtkDataArray* colours;
    vtkDataArray* scalars;
  };
  std::vector<Target> targets = {{m_poly, m_mapper, m_labelColours, m_scalars}};
  if (m_lodPoly) targets.push_back({m_lodPoly, m_lodMapper, m_lodColours, m_lodScalars});
  for (const Target& t : targets) {
    vtkCellData* cd = t.poly->GetCellData();
    if (m_mode == ColourMode::Labels) {
      cd->SetScalars(t.colours);
      t.mapper->ScalarVisibilityOn();
      t.mapper->SetColorModeToDirectScalars();
    } else if (m_mode == ColourMode::Scalar && t.scalars) {
      cd->SetScalars(t.scalars);
      t.mapper->ScalarVisibilityOn();
      t.mapper->SetColorModeToMapScalars();
      t.mapper->SetLookupTable(m_lut);
      t.mapper->UseLookupTableScalarRangeOn();
    } else {
      t.mapper->ScalarVisibilityOff();
    }
    t.poly->Modified();
  }
  m_scalarBar->SetVisibility(m_mode == ColourMode::Scalar && m_scalars);
}

void MeshView::setLodFaces(int threshold, int target, int gpuThreshold) {
  m_lodThreshold = std::max(0, threshold);
  m_lodTarget = std::max(4, target);
  m_lodGpuThreshold = std::max(0, gpuThreshold);
}

bool MeshView::lodActive() const { return m_lodActor->GetVisibility(); }
int MeshView::lodFaceCount() const { return static_cast<int>(m_lodSource.size()); }

void MeshView::refreshLodColours() {
  if (!m_lodPoly || !m_lodColoursStale) return;
  const unsigned char* src = m_labelColours->GetPointer(0);
  unsigned char* dst = m_lodColours->GetPointer(0);
  for (std::size_t k = 0; k < m_lodSource.size(); ++k)
    std::copy(src + 3 * m_lodSource[k], src + 3 * m_lodSource[k] + 3, dst + 3 * k);
  m_lodColours->Modified();
  m_lodColoursStale = false;
}

void MeshView::setInteracting(bool on, bool immediate) {
  if (on) {
    m_lodEndTimer->stop();
    if (!m_lodPoly || !m_mesh || lodActive() || m_hiddenCount > 0) return;
    if (!softwareRenderer() && m_mesh->numFaces() <= m_lodGpuThreshold) return;
    refreshLodColours();
    m_actor->SetVisibility(false);
    m_lodActor->SetVisibility(true);
    update();
    return;
  }
  if (!immediate) {
    if (lodActive()) m_lodEndTimer->start();
    return;
  }
  m_lodEndTimer->stop();
  if (!lodActive()) return;
  m_lodActor->SetVisibility(false);
  m_actor->SetVisibility(m_mesh != nullptr);
  update();
}

void MeshView::setColourMode(ColourMode mode) {
  m_mode = mode;
  applyMode();
  update();
}

void MeshView::setWireframe(bool on) {
  m_wireframe = on;
  m_actor->GetProperty()->SetEdgeVisibility(on);
  update();
}

void MeshView::setFlatShading(bool on) {
  m_flat = on;
  if (!on && !m_haveNormals && m_mesh) {
    // Vertex normals for Gouraud shading. No splitting, no reordering: points and cells keep
    // their ids, so the ID pass still returns core face ids.
    // From the whole mesh, hidden faces included, so showing them again needs no new normals.
    vtkNew<vtkPolyDataNormals> normals;
    const vtkSmartPointer<vtkPolyData> whole = m_hiddenCount > 0 ? toPolyData(*m_mesh) : m_poly;
    normals->SetInputData(whole);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->ComputeCellNormalsOff();
    normals->ComputePointNormalsOn();
    normals->Update();
    m_poly->GetPointData()->SetNormals(normals->GetOutput()->GetPointData()->GetNormals());
    m_haveNormals = true;
  }
  if (on)
    m_actor->GetProperty()->SetInterpolationToFlat();
  else
    m_actor->GetProperty()->SetInterpolationToGouraud();
  update();
}

void MeshView::setMirrorPlane(const Eigen::Vector3d& normal, double offset) {
  if (!m_mesh) return;
  // The plane's section of the bounding box, grown by 5% of its diagonal so the rim shows around the mesh: where
  // the box's 12 edges cross the plane, in order around the plane's normal. Within the box, it neither changes what
  // Reset view frames nor gets clipped by the depth range.
  const double margin = 0.05 * m_mesh->boundingDiagonal();
  const Eigen::Vector3d lo = m_mesh->boundsMin().array() - margin, hi = m_mesh->boundsMax().array() + margin;
  const std::vector<Eigen::Vector3d> section = planeBoxSection(MirrorPlane{normal, offset}, lo, hi);
  if (section.empty()) {  // the plane misses the box
    clearMirrorPlane();
    return;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  std::vector<vtkIdType> ids;
  for (const auto& p : section) ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
  auto polygon = vtkSmartPointer<vtkCellArray>::New();
  polygon->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polygon);
  vtkPolyDataMapper::SafeDownCast(m_planeActor->GetMapper())->SetInputData(poly);
  m_planeActor->SetVisibility(true);
  update();
}

void MeshView::clearMirrorPlane() {
  if (!m_planeActor->GetVisibility()) return;
  m_planeActor->SetVisibility(false);
  update();
}

bool MeshView::mirrorPlaneShown() const { return m_planeActor->GetVisibility(); }

void MeshView::setShowBoundaries(bool on) {
  m_showBoundaries = on;
  rebuildBoundaries();
  update();
}

void MeshView::rebuildBoundaries() {
  m_boundaryActor->SetVisibility(m_showBoundaries && m_mesh != nullptr);
  if (!m_showBoundaries || !m_mesh) return;
  // Hidden faces count as one label of their own: no line between two of them floats in the air,
  // while the edge where a hidden part meets a shown one stays drawn.
  std::vector<int> shown;
  if (m_hiddenCount > 0) {
    shown = m_faceLabels;
    for (std::size_t f = 0; f < shown.size(); ++f)
      if (m_faceHidden[f]) shown[f] = std::numeric_limits<int>::min();
  }
  const auto edges = labelBoundaryEdges(*m_mesh, m_hiddenCount > 0 ? shown : m_faceLabels);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& e : edges) {
    const vtkIdType ids[2] = {e[0], e[1]};
    lines->InsertNextCell(2, ids);
  }
  m_boundaryPoly->SetPoints(m_poly->GetPoints());
  m_boundaryPoly->SetLines(lines);
  m_boundaryPoly->Modified();
}

void MeshView::setCutPath(const std::vector<int>& vertices) {
  auto line = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  const int nv = m_mesh ? m_mesh->numVertices() : 0;
  for (int v : vertices)
    if (v >= 0 && v < nv) ids.push_back(v);
  m_cutPathVertices = static_cast<int>(ids.size());
  // The path as one polyline, and its first point (where a click closes the loop) as a dot.
  auto first = vtkSmartPointer<vtkCellArray>::New();
  if (ids.size() >= 2) line->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  if (!ids.empty()) first->InsertNextCell(1, ids.data());
  m_cutPathPoly->SetPoints(m_poly->GetPoints());
  m_cutPathPoly->SetLines(line);
  m_cutPathPoly->SetVerts(first);
  m_cutPathPoly->Modified();
  m_cutPathActor->SetVisibility(!ids.empty());
  update();
}

void MeshView::setSegmentBorders(const std::vector<int>& segmentOfFace) {
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (m_mesh && static_cast<int>(segmentOfFace.size()) == m_mesh->numFaces())
    for (const auto& e : labelBoundaryEdges(*m_mesh, segmentOfFace)) {
      const vtkIdType ids[2] = {e[0], e[1]};
      lines->InsertNextCell(2, ids);
    }
  m_segmentBorderEdges = static_cast<int>(lines->GetNumberOfCells());
  m_segmentBorderPoly->SetPoints(m_poly->GetPoints());
  m_segmentBorderPoly->SetLines(lines);
  m_segmentBorderPoly->Modified();
  m_segmentBorderActor->SetVisibility(m_segmentBorderEdges > 0);
  update();
}

int MeshView::boundaryEdgeCount() const {
  return m_showBoundaries && m_boundaryPoly->GetLines()
             ? static_cast<int>(m_boundaryPoly->GetLines()->GetNumberOfCells())
             : 0;
}

int MeshView::deviceWidth() const { return static_cast<int>(std::round(width() * devicePixelRatioF())); }
int MeshView::deviceHeight() const { return static_cast<int>(std::round(height() * devicePixelRatioF())); }

bool MeshView::ensureIdBuffer() {
  if (!m_mesh || !isReady()) return false;
  if (m_idValid && m_idGeneration == viewGeneration()) return true;
  setInteracting(false, true);  // ids come from the full mesh, never from the proxy
  const int w = deviceWidth(), h = deviceHeight();
  if (w <= 0 || h <= 0) return false;
  // The selector renders ID passes (actor, cell id low/high 24 bits) into VTK's framebuffers
  // and keeps the pixels; we read them until the camera, the size or the mesh changes.
  makeCurrent();
  vtkOpenGLState* st = renderWindow()->GetState();
  st->Reset();  // Qt may have changed bindings behind VTK's cache
  st->Push();
  const bool boundaries = m_boundaryActor->GetVisibility(), plane = m_planeActor->GetVisibility(),
             path = m_cutPathActor->GetVisibility(), segments = m_segmentBorderActor->GetVisibility();
  m_boundaryActor->SetVisibility(false);
  m_planeActor->SetVisibility(false);
  m_cutPathActor->SetVisibility(false);
  m_segmentBorderActor->SetVisibility(false);
  m_selector->SetArea(0, 0, static_cast<unsigned int>(w - 1), static_cast<unsigned int>(h - 1));
  const bool ok = m_selector->CaptureBuffers();
  m_boundaryActor->SetVisibility(boundaries);
  m_planeActor->SetVisibility(plane);
  m_cutPathActor->SetVisibility(path);
  m_segmentBorderActor->SetVisibility(segments);
  st->Pop();
  doneCurrent();
  m_idValid = ok;
  m_idGeneration = viewGeneration();
  ++m_idPasses;
  update();  // the visible frame is repainted (the selector drew into the render buffer)
  return ok;
}

int MeshView::pickFace(const QPointF& widgetPos) {
  if (!ensureIdBuffer()) return -1;
  // The device pixel containing the point (pixel i covers [i, i+1)), then flipped to VTK's y-up rows.
  const double r = dpr();
  const int x = static_cast<int>(std::floor(widgetPos.x() * r)),
            yDown = static_cast<int>(std::floor(widgetPos.y() * r));
  if (x < 0 || yDown < 0 || x >= deviceWidth() || yDown >= deviceHeight()) return -1;
  unsigned int pos[2] = {static_cast<unsigned int>(x), static_cast<unsigned int>(deviceHeight() - 1 - yDown)};
  const auto info = m_selector->GetPixelInformation(pos, 0);
  if (!info.Valid || info.Prop != m_actor.Get()) return -1;
  return static_cast<int>(info.AttributeID);
}

std::vector<int> MeshView::visibleFacesInRegion(const ScreenRegion& region) {
  std::vector<int> out;
  if (!ensureIdBuffer()) return out;
  const int w = deviceWidth(), h = deviceHeight();
  double x0, y0, x1, y1;
  if (region.kind == ScreenRegion::Kind::Disk) {
    x0 = region.centre.x() - region.radius, x1 = region.centre.x() + region.radius;
    y0 = region.centre.y() - region.radius, y1 = region.centre.y() + region.radius;
  } else if (region.kind == ScreenRegion::Kind::Rectangle) {
    x0 = std::min(region.corner0.x(), region.corner1.x()), x1 = std::max(region.corner0.x(), region.corner1.x());
    y0 = std::min(region.corner0.y(), region.corner1.y()), y1 = std::max(region.corner0.y(), region.corner1.y());
  } else {
    if (region.polygon.empty()) return out;
    x0 = x1 = region.polygon[0].x(), y0 = y1 = region.polygon[0].y();
    for (const auto& p : region.polygon) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
  }
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0))), ix1 = std::min(w - 1, static_cast<int>(std::ceil(x1)));
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0))), iy1 = std::min(h - 1, static_cast<int>(std::ceil(y1)));
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(m_mesh->numFaces()), 0);
  for (int y = iy0; y <= iy1; ++y)
    for (int x = ix0; x <= ix1; ++x) {
      if (!region.contains(Eigen::Vector2d(x + 0.5, y + 0.5))) continue;  // centre of pixel (x, y), y down
      unsigned int pos[2] = {static_cast<unsigned int>(x), static_cast<unsigned int>(h - 1 - y)};
      const auto info = m_selector->GetPixelInformation(pos, 0);
      if (!info.Valid || info.Prop != m_actor.Get()) continue;
      const vtkIdType f = info.AttributeID;
      if (f >= 0 && f < m_mesh->numFaces() && !seen[static_cast<std::size_t>(f)]) {
        seen[static_cast<std::size_t>(f)] = 1;
        out.push_back(static_cast<int>(f));
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

Eigen::Matrix4d MeshView::worldToClip() {
  const int w = std::max(1, deviceWidth()), h = std::max(1, deviceHeight());
  vtkMatrix4x4* m =
      renderer()->GetActiveCamera()->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1, 1);
  Eigen::Matrix4d M;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) M(i, j) = m->GetElement(i, j);
  return M;
}

Eigen::Vector3d MeshView::cameraPosition() {
  double p[3];
  renderer()->GetActiveCamera()->GetPosition(p);
  return {p[0], p[1], p[2]};
}

std::vector<int> MeshView::facesInRegionThrough(const ScreenRegion& region) {
  if (!m_mesh) return {};
  // No clipping-range reset: x/y of the projection do not depend on near/far, and touching the
  // camera would invalidate the cached ID buffer.
  std::vector<int> faces = facesInScreenRegion(*m_mesh, worldToClip(), deviceWidth(), deviceHeight(), region);
  if (m_hiddenCount > 0) std::erase_if(faces, [this](int f) { return faceHidden(f); });
  return faces;
}

Eigen::Vector2d MeshView::projectToWidget(const Eigen::Vector3d& world) {
  const Eigen::Vector4d c = worldToClip() * Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  const double r = devicePixelRatioF();
  // NDC -> device pixels (y down) -> logical pixels. Pixel centres sit at integer + 0.5 in NDC
  // terms; a device pixel index i covers [i, i+1).
  const double xd = (c.x() / c.w() + 1.0) * 0.5 * deviceWidth();
  const double yd = (1.0 - c.y() / c.w()) * 0.5 * deviceHeight();
  return {xd / r, yd / r};
}

}  // namespace partscope::widgets
