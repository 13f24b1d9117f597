#pragma once
// MeshView: shows a partscope::Mesh in a VtkViewport with per-face label colours, plain shading or
// a per-face scalar with a colour bar; wireframe, flat/smooth shading and label-boundary lines.
// Face picking reads a cached colour-buffer ID pass (vtkHardwareSelector), so only VISIBLE faces
// are ever picked and a brush stroke does not re-render ids per mouse move.
// GUI thread only: the vtkPolyData is built here from core arrays.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "mesh/polygon_soup.h"
#include "mesh/selection.h"
#include "vtk_viewport.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkUnsignedCharArray;
class vtkDoubleArray;
class vtkScalarBarActor;
class vtkLookupTable;
class vtkHardwareSelector;

namespace partscope::widgets {

class MeshView : public VtkViewport {
  Q_OBJECT
 public:
  enum class ColourMode { Labels, Shading, Scalar };

  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  // Shows mesh (shared, immutable) and resets the camera. Labels are cleared to unlabelled.
  void setMesh(std::shared_ptr<const Mesh> mesh);
  const std::shared_ptr<const Mesh>& mesh() const { return m_mesh; }

  // Colour per face from faceLabels (size numFaces; -1 = unlabelled grey) and palette (label id ->
  // colour). Pre: sizes fit (faces with an id outside the palette are drawn unlabelled).
  void setLabels(const std::vector<int>& faceLabels, const std::vector<Rgb>& palette);
  // The same and setHiddenLabels(hiddenLabels) in one pass (ids that changed with the labels).
  void setLabels(const std::vector<int>& faceLabels, const std::vector<Rgb>& palette,
                 const std::vector<char>& hiddenLabels);
  // The label id shown on a face (-1: unlabelled or out of range).
  int faceLabelAt(int face) const {
    return face >= 0 && static_cast<std::size_t>(face) < m_faceLabels.size()
               ? m_faceLabels[static_cast<std::size_t>(face)]
               : -1;
  }
  // Recolours only the given faces (the brush fast path); faceLabels is the whole array.
  void updateFaceLabels(const std::vector<int>& faces, const std::vector<int>& faceLabels,
                        const std::vector<Rgb>& palette);
  // Per-face scalar (size numFaces; NaN drawn grey) shown in ColourMode::Scalar with a colour bar.
  void setFaceScalars(const std::vector<double>& values, const QString& title);

  // Faces whose label id l has hidden[l] != 0 are neither drawn nor picked (their triangles are
  // collapsed to a point in the VTK copy, so cell i is still face i) and the paint-through region
  // leaves them out; the faces follow their labels through setLabels / updateFaceLabels. Empty = all
  // shown. Label boundaries are not drawn between two hidden faces. The interaction proxy is not
  // used while faces are hidden. setMesh shows all again.
  void setHiddenLabels(const std::vector<char>& hidden);
  bool faceHidden(int face) const {
    return face >= 0 && static_cast<std::size_t>(face) < m_faceHidden.size() &&
           m_faceHidden[static_cast<std::size_t>(face)];
  }
  int hiddenFaceCount() const { return m_hiddenCount; }

  void setColourMode(ColourMode mode);
  ColourMode colourMode() const { return m_mode; }
  void setWireframe(bool on);
  bool wireframe() const { return m_wireframe; }
  void setFlatShading(bool on);
  bool flatShading() const { return m_flat; }
  // The plane normal . x = offset (a mirror plane: Edit > Mirror painting) drawn translucent, as its section of the
  // mesh's bounding box (grown by 5% of the diagonal); never picked, and left out of the id pass. setMesh removes it,
  // and so does a plane that misses the box. Pre: normal is a unit vector.
  void setMirrorPlane(const Eigen::Vector3d& normal, double offset);
  void clearMirrorPlane();
  bool mirrorPlaneShown() const;
  // A path along mesh edges (vertex ids in order: the Cut tool's path) drawn as a thick line in front of the faces,
  // never picked and left out of the id pass; an empty list (or clearCutPath) removes it, and so does setMesh. Ids
  // outside the mesh are left out.
  void setCutPath(const std::vector<int>& vertices);
  void clearCutPath() { setCutPath({}); }
  int cutPathVertexCount() const { return m_cutPathVertices; }
  // The borders between candidate segments (per face a segment id: the Segments tool's segments) drawn as thin blue
  // lines, never picked and left out of the id pass; an empty list (or one of another size) removes them, and so
  // does setMesh.
  void setSegmentBorders(const std::vector<int>& segmentOfFace);
  int segmentBorderEdgeCount() const { return m_segmentBorderEdges; }
  void setShowBoundaries(bool on);
  bool showBoundaries() const { return m_showBoundaries; }
  // Label-boundary edges drawn now (0 while boundaries are off).
  int boundaryEdgeCount() const;

  // Face under a widget position (logical pixels), or -1 (background). Visible faces only.
  int pickFace(const QPointF& widgetPos);
  // Visible faces with at least one pixel inside region (device pixels, y down), sorted.
  std::vector<int> visibleFacesInRegion(const ScreenRegion& deviceRegion);
  // Faces whose projected centroid is inside region, visible or not ("paint through"), sorted.
  std::vector<int> facesInRegionThrough(const ScreenRegion& deviceRegion);
  // Projection of a world point to widget (logical) coordinates using the current camera.
  Eigen::Vector2d projectToWidget(const Eigen::Vector3d& world);
  // World -> clip matrix of the current camera and viewport aspect.
  Eigen::Matrix4d worldToClip();
  Eigen::Vector3d cameraPosition();
  int deviceWidth() const;
  int deviceHeight() const;

  // How many ID passes were rendered (each camera/mesh/size change costs one, lazily).
  int idPassCount() const { return m_idPasses; }
  // When on, the ID buffer is re-captured 300 ms after the view stops changing, so the first
  // brush dab after an orbit does not wait for it (the capture costs a few frames).
  void setPrefetchPicking(bool on);
  // Forgets the ID buffer (mesh geometry or visibility changed).
  void invalidatePicking() { m_idValid = false; }

  // Level of detail while the camera moves. A mesh with more than `threshold` faces gets a
  // vertex-clustering proxy of about `target` faces (core/mesh/decimation.h, built in setMesh),
  // drawn while the camera is dragged or zoomed, with the current label colours or scalars; the
  // full mesh is drawn again 150 ms after the interaction ends. Picking never uses the proxy.
  // The proxy is used on software renderers (softwareRenderer()), and on GPUs only above
  // `gpuThreshold` faces, where even a GPU drops frames. Defaults: 400,000 / 100,000 / 5,000,000
  // (docs/RESULTS.md, annotation app). threshold 0 = never. Takes effect at the next setMesh.
  void setLodFaces(int threshold, int target, int gpuThreshold = 5000000);
  // Starts / ends an interaction as the mouse does (tests and the benchmark drive the camera
  // directly). immediate = draw the full mesh at once instead of after 150 ms.
  void setInteracting(bool on, bool immediate = false);
  bool lodActive() const;                             // the proxy is what is drawn now
  int lodFaceCount() const;                           // faces of the proxy, 0 when the mesh has none
  double lodBuildMs() const { return m_lodBuildMs; }  // time setMesh spent building it

 protected:
  void cameraInteractionStarted() override { setInteracting(true); }
  void cameraInteractionEnded() override { setInteracting(false); }

 private:
  void refreshLodColours();
  // Re-evaluates whether the given faces (all when null) are hidden and rewrites their cells;
  // returns whether any face changed.
  bool refreshHidden(const std::vector<int>* faces);
  bool ensureIdBuffer();
  void rebuildBoundaries();
  void applyMode();
  Rgb colourFor(int label, const std::vector<Rgb>& palette) const;

  std::shared_ptr<const Mesh> m_mesh;
  std::vector<int> m_faceLabels;
  std::vector<Rgb> m_palette;
  std::vector<char> m_hiddenLabels;  // per label id
  std::vector<char> m_faceHidden;    // per face
  int m_hiddenCount = 0;
  vtkSmartPointer<vtkPolyData> m_poly;
  vtkSmartPointer<vtkPolyDataMapper> m_mapper;
  vtkSmartPointer<vtkActor> m_actor;
  vtkSmartPointer<vtkUnsignedCharArray> m_labelColours;
  vtkSmartPointer<vtkDoubleArray> m_scalars;
  vtkSmartPointer<vtkLookupTable> m_lut;
  vtkSmartPointer<vtkScalarBarActor> m_scalarBar;
  vtkSmartPointer<vtkPolyData> m_boundaryPoly;
  vtkSmartPointer<vtkActor> m_boundaryActor;
  vtkSmartPointer<vtkActor> m_planeActor;      // setMirrorPlane
  vtkSmartPointer<vtkPolyData> m_cutPathPoly;  // setCutPath
  vtkSmartPointer<vtkActor> m_cutPathActor;
  int m_cutPathVertices = 0;
  vtkSmartPointer<vtkPolyData> m_segmentBorderPoly;  // setSegmentBorders
  vtkSmartPointer<vtkActor> m_segmentBorderActor;
  int m_segmentBorderEdges = 0;
  vtkSmartPointer<vtkHardwareSelector> m_selector;
  ColourMode m_mode = ColourMode::Labels;
  bool m_wireframe = false;
  bool m_flat = true;
  bool m_showBoundaries = false;
  bool m_haveNormals = false;
  bool m_idValid = false;
  int m_idPasses = 0;
  std::uint64_t m_idGeneration = 0;
  bool m_prefetch = false;
  class QTimer* m_prefetchTimer = nullptr;
  // Interaction LOD.
  int m_lodThreshold = 400000;
  int m_lodTarget = 100000;
  int m_lodGpuThreshold = 5000000;
  std::vector<int> m_lodSource;  // proxy face -> mesh face
  vtkSmartPointer<vtkPolyData> m_lodPoly;
  vtkSmartPointer<vtkPolyDataMapper> m_lodMapper;
  vtkSmartPointer<vtkActor> m_lodActor;
  vtkSmartPointer<vtkUnsignedCharArray> m_lodColours;
  vtkSmartPointer<vtkDoubleArray> m_lodScalars;
  bool m_lodColoursStale = true;
  double m_lodBuildMs = 0.0;
  class QTimer* m_lodEndTimer = nullptr;
};

}  // namespace partscope::widgets
