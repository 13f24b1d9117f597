#pragma once
// ToolController: turns mouse events on a MeshView into document edits. Installed as an event
// filter on the view: with a tool active, left-button events belong to the tool and never reach
// VTK's camera (Alt+left, middle, right and the wheel still move the camera).
// Tools: brush / eraser (a radius in screen pixels, or a geodesic radius on the surface; visible
// faces only unless paint-through), angle-bounded fill, connected-component fill, rectangle and lasso (label the faces
// inside), cut along a path, whole segments, pick.
#include <QObject>
#include <QPointF>
#include <QRubberBand>
#include <memory>
#include <vector>

#include "label_document.h"
#include "mesh/cut_path.h"
#include "mesh_view.h"

namespace partscope::app {

class ToolController : public QObject {
  Q_OBJECT
 public:
  enum class Tool { Camera, Brush, Eraser, Fill, Component, Rectangle, Lasso, Cut, Segment, Pick };
  // Brush footprint: a disk of brushRadius() screen pixels, or the faces within
  // geodesicRadiusPercent() % of the bounding-box diagonal of the face under the cursor, measured
  // on the surface (core geodesicDisk).
  enum class BrushMode { ScreenPixels, Geodesic };

  ToolController(widgets::MeshView* view, LabelDocument* doc, QObject* parent = nullptr);

  void setTool(Tool tool);
  Tool tool() const { return m_tool; }
  void setCurrentLabel(int label) { m_label = label; }
  int currentLabel() const { return m_label; }
  void setBrushRadius(double logicalPixels) { m_radius = logicalPixels; }  // widget (logical) pixels
  double brushRadius() const { return m_radius; }
  void setBrushMode(BrushMode mode) { m_brushMode = mode; }
  BrushMode brushMode() const { return m_brushMode; }
  void setGeodesicRadiusPercent(double percent) { m_geodesicPercent = percent; }  // of the bbox diagonal, > 0
  double geodesicRadiusPercent() const { return m_geodesicPercent; }
  // The geodesic brush radius in mesh units for the current mesh (0 without a mesh).
  double geodesicRadius() const;
  void setPaintThrough(bool on) { m_through = on; }  // brush/rect/lasso also reach hidden faces
  bool paintThrough() const { return m_through; }
  void setFillAngleDegrees(double deg) { m_fillAngle = deg; }  // dihedral threshold of the fill
  double fillAngleDegrees() const { return m_fillAngle; }

  // Mirror painting: per face, the face its mirror image lands on (core mirrorFaceMap; -1 = none), or empty = off.
  // While on, every brush, eraser, fill, rectangle and lasso edit also gives the mirror faces of the faces it
  // labels the label of the other side (core mirroredLabel: left_arm -> right_arm, the same label for a name
  // without a side; added to the palette when absent), in the same undo step. A map of another size is refused
  // (off), and a new mesh (LabelDocument::meshReset) turns it off.
  void setMirrorFaces(std::vector<int> mirrorOfFace);
  bool mirroring() const { return !m_mirror.empty(); }

  // Tool actions at widget positions (what the mouse handlers call; public for scripting/bench).
  int brushAt(const QPointF& widgetPos, int label);  // returns faces changed
  // Brush along a segment: disks every radius/2 so a fast mouse move leaves no gaps.
  int brushAlong(const QPointF& from, const QPointF& to, int label);
  int fillAt(const QPointF& widgetPos, int label);
  int componentAt(const QPointF& widgetPos, int label);
  int regionSelect(const ScreenRegion& deviceRegion, int label);

  // Cut tool (core/mesh/cut_path.h): each click adds a point, the corner of the face under the mouse nearest the
  // click, and the path runs to it along the edges, preferring concave creases. A click on the first point again
  // (within 10 pixels) closes the loop; Enter (endCut) ends an open path; Backspace (undoCutPoint) takes the last
  // point back. Once the path is ended, a click on a face gives the faces on its side of the path, of the clicked
  // face's label, the current label as one undo step (facesInsideCut), and the next click starts a new path. Returns
  // the faces changed (0 while points are being added). Another tool or another mesh drops the path.
  int cutClickAt(const QPointF& widgetPos, int label);
  void endCut();
  void undoCutPoint();
  void resetCut();
  int cutPointCount() const { return static_cast<int>(m_cutClicks.size()); }
  bool cutEnded() const { return m_cutEnded; }
  bool cutClosed() const { return m_cutClosed; }
  // The path so far, vertex ids in order (closed: the last is the first).
  std::vector<int> cutPath() const;

  // Segments tool: per face of the open mesh its candidate segment (core segmentShape, computed by the window when
  // the tool is chosen: segmentsWanted), or empty. A click gives the whole segment under the mouse the current label;
  // a drag, every segment it passes, as one undo step (locked and hidden labels kept, as by every tool); Shift+click
  // splits a segment (splitSegmentAt); Ctrl+click labels a segment and the segments like it (similarSegmentsAt).
  // Their borders are drawn while the tool is on. Segments of another size are refused (cleared); a new mesh clears
  // them. similar: per segment, the segments like it (core similarSegments), or empty (Ctrl+click then labels the
  // segment alone); a list of another length is dropped.
  void setSegments(std::vector<int> segmentOfFace, std::vector<std::vector<int>> similar = {});
  bool hasSegments() const { return !m_segmentOfFace.empty(); }
  int segmentCount() const { return static_cast<int>(m_segmentFaces.size()); }
  const std::vector<int>& segmentOfFace() const { return m_segmentOfFace; }
  // Returns the faces changed (0 without segments, on the background or on the segment the drag labelled last).
  int segmentAt(const QPointF& widgetPos, int label);
  // Shift+click with the Segments tool: asks for the segment under the mouse to be split into finer pieces
  // (segmentSplitWanted; the window computes them and gives the tool the new segments). Labels nothing. Returns the
  // segment, or -1 (no segments, the background).
  int splitSegmentAt(const QPointF& widgetPos);
  // Ctrl+click with the Segments tool: the segment under the mouse takes the label, and so do the unlabelled faces of
  // the segments like it (faces with a label keep it), as one undo step. Returns the faces changed.
  int similarSegmentsAt(const QPointF& widgetPos, int label);
  bool hasSimilarSegments() const { return !m_similarSegments.empty(); }
  const std::vector<std::vector<int>>& similarSegmentLists() const { return m_similarSegments; }

 signals:
  void toolChanged(Tool tool);
  // Pick tool result: face id (-1 = background), its label, its area.
  void picked(int face, int label, double area);
  void message(const QString& text);
  // The Segments tool was chosen and the open mesh has no segments yet, or another mesh was opened with the tool on.
  void segmentsWanted();
  // Shift+click on a segment with the Segments tool: split it (core splitSegment), then setSegments.
  void segmentSplitWanted(int segment);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  ScreenRegion diskAt(const QPointF& widgetPos) const;
  // Faces a brush dab at widgetPos covers (either mode; visibility rule applied).
  std::vector<int> brushFaces(const QPointF& widgetPos);
  int paintLabel() const { return m_tool == Tool::Eraser ? kUnlabelled : m_label; }
  // m_doc->paintFaces, with a message when faces of locked or hidden labels were left as they were.
  int paint(const std::vector<int>& faces, int label, const QString& text);
  // The Segments tool's segment under the mouse, or -1 (the background; none computed yet, with a message).
  int segmentUnder(const QPointF& widgetPos);
  // The label the mirror faces of a `label` edit get (kUnlabelled for the eraser), added when absent; -2 when not
  // mirroring or when that label is hidden.
  int mirrorLabelFor(int label);
  // Adds the leg to vertex v (closing the loop when v is the first point); false when v cannot be reached.
  bool addCutPoint(int v);
  void showCut();

  widgets::MeshView* m_view;
  LabelDocument* m_doc;
  Tool m_tool = Tool::Camera;
  int m_label = 0;
  double m_radius = 12.0;
  BrushMode m_brushMode = BrushMode::ScreenPixels;
  double m_geodesicPercent = 3.0;
  std::vector<char> m_visible;  // geodesic brush: per face, visible at the stroke's start (camera is fixed)
  bool m_through = false;
  double m_fillAngle = 30.0;
  std::vector<int> m_mirror;  // per face its mirror face (-1 none); empty: mirror painting off
  bool m_dragging = false;
  QPointF m_pressPos;
  QPointF m_lastPos;                     // previous brush position of the stroke
  std::vector<Eigen::Vector2d> m_lasso;  // device pixels
  QRubberBand* m_band = nullptr;
  // Cut tool: the graph of the mesh it was built for (on the first click), the clicked vertices, and per click after
  // the first the leg to it (its vertices after the previous point); a closing leg is the last one.
  std::shared_ptr<const Mesh> m_cutMesh;
  std::unique_ptr<CutGraph> m_cutGraph;
  std::vector<int> m_cutClicks;
  std::vector<std::vector<int>> m_cutLegs;
  bool m_cutEnded = false;
  bool m_cutClosed = false;
  // Segments tool: per face its segment, per segment its faces (ascending), the segment a drag labelled last.
  std::vector<int> m_segmentOfFace;
  std::vector<std::vector<int>> m_segmentFaces;
  std::vector<std::vector<int>> m_similarSegments;  // per segment, the segments like it (empty: not known)
  int m_lastSegment = -1;
};

}  // namespace partscope::app
