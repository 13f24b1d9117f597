#include "tool_controller.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPointer>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/selection.h"

namespace partscope::app {

ToolController::ToolController(widgets::MeshView* view, LabelDocument* doc, QObject* parent)
    : QObject(parent), m_view(view), m_doc(doc) {
  m_view->installEventFilter(this);
  // The filter reads the document: it comes off when the document goes. A window deletes its
  // children in creation order, the document before the view, whose destructor still delivers
  // events here (ASan: use after free).
  const QPointer<widgets::MeshView> guard(view);
  connect(doc, &QObject::destroyed, this, [this, guard] {
    if (guard) guard->removeEventFilter(this);
  });
  m_band = new QRubberBand(QRubberBand::Rectangle, m_view);
  // A mirror map belongs to one mesh: another mesh turns mirror painting off until a map for it is set.
  connect(doc, &LabelDocument::meshReset, this, [this] {
    m_mirror.clear();
    resetCut();
    m_cutGraph.reset();  // and the previous mesh with it
    m_cutMesh.reset();
    setSegments({});
    if (m_tool == Tool::Segment && m_doc->hasMesh()) emit segmentsWanted();  // the next shape, with the tool on
  });
}

void ToolController::setTool(Tool tool) {
  if (tool != m_tool) resetCut();
  // The segment borders are drawn while the Segments tool is on (the segments are kept for its next use).
  if (tool != m_tool && (tool == Tool::Segment || m_tool == Tool::Segment))
    m_view->setSegmentBorders(tool == Tool::Segment ? m_segmentOfFace : std::vector<int>{});
  m_tool = tool;
  m_view->setCursor(tool == Tool::Camera ? Qt::ArrowCursor : Qt::CrossCursor);
  m_view->setPrefetchPicking(tool != Tool::Camera);
  emit toolChanged(tool);
  if (tool == Tool::Cut)
    emit message(tr("Cut: click points along where the part should end; the path follows the creases between them"));
  if (tool == Tool::Segment && !hasSegments() && m_doc->hasMesh()) emit segmentsWanted();
}

ScreenRegion ToolController::diskAt(const QPointF& p) const {
  const double r = m_view->dpr();
  ScreenRegion d;
  d.kind = ScreenRegion::Kind::Disk;
  d.centre = {p.x() * r, p.y() * r};
  d.radius = m_radius * r;
  return d;
}

double ToolController::geodesicRadius() const {
  if (!m_doc->hasMesh()) return 0.0;
  const auto& V = m_doc->mesh()->vertices();
  if (V.rows() == 0) return 0.0;
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  return diagonal * m_geodesicPercent / 100.0;
}

std::vector<int> ToolController::brushFaces(const QPointF& widgetPos) {
  if (m_brushMode == BrushMode::ScreenPixels) {
    const ScreenRegion disk = diskAt(widgetPos);
    // The visible faces come from the cached ID buffer: no re-render per mouse move.
    return m_through ? m_view->facesInRegionThrough(disk) : m_view->visibleFacesInRegion(disk);
  }
  const int seed = m_view->pickFace(widgetPos);
  if (seed < 0) return {};
  std::vector<int> faces = geodesicDisk(*m_doc->mesh(), seed, geodesicRadius());
  if (!m_through) {
    // A geodesic disk can wrap around a thin part onto hidden faces: keep the visible ones. The
    // visible set is taken once per stroke from the ID buffer (the camera does not move meanwhile).
    const int n = m_doc->mesh()->numFaces();
    if (static_cast<int>(m_visible.size()) != n) {
      m_visible.assign(static_cast<std::size_t>(n), 0);
      ScreenRegion all;
      all.kind = ScreenRegion::Kind::Rectangle;
      all.corner0 = {0.0, 0.0};
      all.corner1 = {static_cast<double>(m_view->deviceWidth()), static_cast<double>(m_view->deviceHeight())};
      for (int f : m_view->visibleFacesInRegion(all)) m_visible[static_cast<std::size_t>(f)] = 1;
    }
    std::erase_if(faces, [this](int f) { return !m_visible[static_cast<std::size_t>(f)]; });
  }
  return faces;
}

void ToolController::setMirrorFaces(std::vector<int> mirrorOfFace) {
  const bool fits = m_doc->hasMesh() && static_cast<int>(mirrorOfFace.size()) == m_doc->mesh()->numFaces();
  m_mirror = fits ? std::move(mirrorOfFace) : std::vector<int>{};
}

int ToolController::mirrorLabelFor(int label) {
  if (!mirroring()) return -2;
  if (label < 0 || label >= m_doc->labeling().numLabels()) return label;  // kUnlabelled: the eraser
  const std::string& name = m_doc->labeling().names[static_cast<std::size_t>(label)];
  const std::string other = mirroredLabelName(name);
  if (other == name) return label;
  const int id = m_doc->findLabel(QString::fromStdString(other));
  if (id < 0) return m_doc->addLabel(QString::fromStdString(other));
  return m_doc->isLabelHidden(id) ? -2 : id;
}

int ToolController::paint(const std::vector<int>& faces, int label, const QString& text) {
  int changed = 0;
  if (const int other = mirrorLabelFor(label); other != -2) {
    std::vector<int> mirrored;
    mirrored.reserve(faces.size());
    for (int f : faces)
      if (f >= 0 && static_cast<std::size_t>(f) < m_mirror.size() && m_mirror[static_cast<std::size_t>(f)] >= 0)
        mirrored.push_back(m_mirror[static_cast<std::size_t>(f)]);
    changed = m_doc->paintFaces(faces, label, mirrored, other, text);
  } else {
    changed = m_doc->paintFaces(faces, label, text);
  }
  if (const int kept = m_doc->facesLeftAlone(); kept > 0)
    emit message(tr("%1: %2 faces of locked or hidden labels left as they were").arg(text).arg(kept));
  return changed;
}

int ToolController::brushAt(const QPointF& widgetPos, int label) {
  if (!m_doc->hasMesh() || label >= m_doc->labeling().numLabels()) return 0;
  if (!m_dragging) m_visible.clear();  // a single dab from code: the camera may have moved
  return paint(brushFaces(widgetPos), label, label == kUnlabelled ? tr("Erase") : tr("Brush"));
}

int ToolController::brushAlong(const QPointF& from, const QPointF& to, int label) {
  if (!m_doc->hasMesh() || label >= m_doc->labeling().numLabels()) return 0;
  if (!m_dragging) m_visible.clear();
  const QPointF d = to - from;
  const double len = std::hypot(d.x(), d.y());
  // Dabs every radius/2 pixels (the geodesic footprint's screen size is unknown: every 3 px).
  const double spacing = m_brushMode == BrushMode::ScreenPixels ? std::max(1.0, m_radius / 2) : 3.0;
  const int steps = std::max(1, static_cast<int>(std::ceil(len / spacing)));
  std::vector<int> faces;
  for (int i = 1; i <= steps; ++i) {
    const auto f = brushFaces(from + d * (static_cast<double>(i) / steps));
    faces.insert(faces.end(), f.begin(), f.end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return paint(faces, label, label == kUnlabelled ? tr("Erase") : tr("Brush"));
}

int ToolController::fillAt(const QPointF& widgetPos, int label) {
  const int face = m_view->pickFace(widgetPos);
  if (face < 0 || label >= m_doc->labeling().numLabels()) return 0;
  AngleFillOptions o;
  o.maxDihedral = m_fillAngle * M_PI / 180.0;
  const auto faces = angleBoundedFill(*m_doc->mesh(), face, m_doc->faceLabels(), o);
  return paint(faces, label, tr("Fill"));
}

int ToolController::componentAt(const QPointF& widgetPos, int label) {
  const int face = m_view->pickFace(widgetPos);
  if (face < 0 || label >= m_doc->labeling().numLabels()) return 0;
  return paint(connectedComponentFaces(*m_doc->mesh(), face), label, tr("Fill component"));
}

int ToolController::regionSelect(const ScreenRegion& region, int label) {
  if (!m_doc->hasMesh() || label >= m_doc->labeling().numLabels()) return 0;
  const auto faces = m_through ? m_view->facesInRegionThrough(region) : m_view->visibleFacesInRegion(region);
  return paint(faces, label, region.kind == ScreenRegion::Kind::Polygon ? tr("Lasso") : tr("Rectangle"));
}

void ToolController::setSegments(std::vector<int> segmentOfFace, std::vector<std::vector<int>> similar) {
  m_segmentFaces.clear();
  m_similarSegments.clear();
  m_lastSegment = -1;
  m_segmentOfFace.clear();
  const int nf = m_doc->hasMesh() ? m_doc->mesh()->numFaces() : 0;
  if (static_cast<int>(segmentOfFace.size()) != nf || nf == 0) {
    m_view->setSegmentBorders({});
    return;
  }
  for (int f = 0; f < nf; ++f) {
    const int s = segmentOfFace[static_cast<std::size_t>(f)];
    if (s < 0) continue;  // a face outside every segment is not labelled by a click
    if (s >= static_cast<int>(m_segmentFaces.size())) m_segmentFaces.resize(static_cast<std::size_t>(s) + 1);
    m_segmentFaces[static_cast<std::size_t>(s)].push_back(f);
  }
  m_segmentOfFace = std::move(segmentOfFace);
  if (similar.size() == m_segmentFaces.size()) m_similarSegments = std::move(similar);
  if (m_tool == Tool::Segment) m_view->setSegmentBorders(m_segmentOfFace);
}

int ToolController::segmentUnder(const QPointF& widgetPos) {
  if (!hasSegments()) {
    emit message(tr("Segments: the segments of this mesh are not computed yet"));
    return -1;
  }
  const int face = m_view->pickFace(widgetPos);
  return face < 0 ? -1 : m_segmentOfFace[static_cast<std::size_t>(face)];
}

int ToolController::segmentAt(const QPointF& widgetPos, int label) {
  const int s = segmentUnder(widgetPos);
  if (s < 0 || label >= m_doc->labeling().numLabels() || (m_dragging && s == m_lastSegment)) return 0;
  m_lastSegment = s;
  return paint(m_segmentFaces[static_cast<std::size_t>(s)], label, tr("Segment"));
}

int ToolController::similarSegmentsAt(const QPointF& widgetPos, int label) {
  const int s = segmentUnder(widgetPos);
  if (s < 0 || label >= m_doc->labeling().numLabels()) return 0;
  std::vector<int> faces = m_segmentFaces[static_cast<std::size_t>(s)];
  int like = 0;
  if (!m_similarSegments.empty()) {
    const std::vector<int>& labels = m_doc->faceLabels();
    for (int t : m_similarSegments[static_cast<std::size_t>(s)]) {
      const std::size_t before = faces.size();
      for (int f : m_segmentFaces[static_cast<std::size_t>(t)])
        if (labels[static_cast<std::size_t>(f)] == kUnlabelled) faces.push_back(f);
      like += faces.size() > before ? 1 : 0;
    }
  }
  const int changed = paint(faces, label, tr("Segment and the segments like it"));
  emit message(m_similarSegments.empty()
                   ? tr("Segments: the segments like this one are not known yet; segment %1 alone").arg(s + 1)
                   : tr("Segments: segment %1 and %2 unlabelled segments like it").arg(s + 1).arg(like));
  return changed;
}

int ToolController::splitSegmentAt(const QPointF& widgetPos) {
  const int s = segmentUnder(widgetPos);
  if (s >= 0) emit segmentSplitWanted(s);
  return s;
}

std::vector<int> ToolController::cutPath() const {
  std::vector<int> path;
  if (m_cutClicks.empty()) return path;
  path.push_back(m_cutClicks.front());
  for (const auto& leg : m_cutLegs) path.insert(path.end(), leg.begin(), leg.end());
  return path;
}

void ToolController::showCut() { m_view->setCutPath(cutPath()); }

void ToolController::resetCut() {
  m_cutClicks.clear();
  m_cutLegs.clear();
  m_cutEnded = m_cutClosed = false;
  m_view->clearCutPath();
}

bool ToolController::addCutPoint(int v) {
  if (!m_cutGraph || m_cutMesh != m_doc->mesh()) {
    m_cutMesh = m_doc->mesh();
    m_cutGraph = std::make_unique<CutGraph>(*m_cutMesh);  // a fraction of a second at 1M faces, once per mesh
  }
  if (m_cutClicks.empty()) {
    m_cutClicks.push_back(v);
    return true;
  }
  std::vector<int> leg = m_cutGraph->path(m_cutClicks.back(), v);
  if (leg.empty()) return false;
  leg.erase(leg.begin());
  m_cutLegs.push_back(std::move(leg));
  if (v == m_cutClicks.front()) {
    m_cutClosed = m_cutEnded = true;
  } else {
    m_cutClicks.push_back(v);
  }
  return true;
}

int ToolController::cutClickAt(const QPointF& widgetPos, int label) {
  if (!m_doc->hasMesh() || label >= m_doc->labeling().numLabels()) return 0;
  const int face = m_view->pickFace(widgetPos);
  if (face < 0) return 0;
  if (m_cutEnded) {
    const std::vector<int> faces = facesInsideCut(*m_doc->mesh(), cutPath(), face, m_doc->faceLabels());
    resetCut();
    return paint(faces, label, tr("Cut"));
  }
  // The corner of the face nearest the click on the screen; the first point when the click is within 10 px of it.
  const Mesh& mesh = *m_doc->mesh();
  const Eigen::Vector2d click(widgetPos.x(), widgetPos.y());
  int v = mesh.faces()(face, 0);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const int c = mesh.faces()(face, k);
    const double d = (m_view->projectToWidget(mesh.vertex(c)) - click).norm();
    if (d < best) best = d, v = c;
  }
  if (m_cutClicks.size() >= 3 && (m_view->projectToWidget(mesh.vertex(m_cutClicks.front())) - click).norm() <= 10.0)
    v = m_cutClicks.front();
  if (!m_cutClicks.empty() && v == m_cutClicks.back()) return 0;  // the same point again
  if (!m_cutClicks.empty() && v == m_cutClicks.front() && m_cutClicks.size() < 3) {
    emit message(tr("Cut: a loop needs three points before it closes"));
    return 0;
  }
  if (!addCutPoint(v)) {
    emit message(tr("Cut: that point is on another piece of the mesh"));
    return 0;
  }
  showCut();
  emit message(m_cutClosed ? tr("Cut: the loop is closed; click the side to label")
                           : tr("Cut: %1 points; click the first point to close the loop, Enter to end an open path, "
                                "Backspace to take the last point back")
                                 .arg(m_cutClicks.size()));
  return 0;
}

void ToolController::endCut() {
  if (m_cutEnded || m_cutClicks.size() < 2) return;
  m_cutEnded = true;
  emit message(tr("Cut: the path is ended; click the side to label (faces of the clicked face's label only)"));
}

void ToolController::undoCutPoint() {
  if (m_cutClicks.empty()) return;
  if (m_cutClosed) {
    m_cutLegs.pop_back();  // the closing leg
    m_cutClosed = false;
  } else {
    m_cutClicks.pop_back();
    if (!m_cutLegs.empty()) m_cutLegs.pop_back();
  }
  m_cutEnded = false;
  showCut();
}

bool ToolController::eventFilter(QObject* watched, QEvent* e) {
  if (watched != m_view || m_tool == Tool::Camera || !m_doc->hasMesh()) return false;
  const auto type = e->type();
  if (type == QEvent::KeyPress && m_tool == Tool::Cut) {
    const int key = static_cast<QKeyEvent*>(e)->key();
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
      endCut();
      return true;
    }
    if (key == Qt::Key_Backspace) {
      undoCutPoint();
      return true;
    }
    return false;
  }
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease &&
      type != QEvent::MouseButtonDblClick)
    return false;
  auto* me = static_cast<QMouseEvent*>(e);
  // Alt+left, middle, right: camera (forwarded to VTK). Moves without a drag are ignored too.
  if (type != QEvent::MouseMove && (me->button() != Qt::LeftButton || (me->modifiers() & Qt::AltModifier)))
    return false;
  if (type == QEvent::MouseMove && !m_dragging) return false;
  const QPointF p = me->position();
  const double r = m_view->dpr();
  try {
    if (type == QEvent::MouseButtonPress || type == QEvent::MouseButtonDblClick) {
      m_dragging = true;
      m_pressPos = p;
      switch (m_tool) {
        case Tool::Brush:
        case Tool::Eraser:
          m_visible.clear();             // re-read visibility for this stroke (geodesic mode)
          mirrorLabelFor(paintLabel());  // a label the other side needs is added before the stroke, not inside it
          m_doc->beginStroke();
          brushAt(p, paintLabel());
          m_lastPos = p;
          break;
        case Tool::Fill:
          fillAt(p, m_label);
          m_dragging = false;
          break;
        case Tool::Component:
          componentAt(p, m_label);
          m_dragging = false;
          break;
        case Tool::Rectangle:
          m_band->setGeometry(QRect(p.toPoint(), QSize(1, 1)));
          m_band->show();
          break;
        case Tool::Lasso:
          m_lasso = {{p.x() * r, p.y() * r}};
          break;
        case Tool::Cut:
          cutClickAt(p, m_label);
          m_dragging = false;
          break;
        case Tool::Segment:
          if (me->modifiers() & Qt::ShiftModifier) {  // Shift+click: split the segment (the window computes it)
            splitSegmentAt(p);
            m_dragging = false;
            break;
          }
          mirrorLabelFor(m_label);  // as the brush: a label the other side needs is added before the stroke
          m_doc->beginStroke();
          if (me->modifiers() & Qt::ControlModifier) {  // Ctrl+click: the segment and the unlabelled ones like it
            similarSegmentsAt(p, m_label);
            m_dragging = false;
            break;
          }
          m_lastSegment = -1;
          segmentAt(p, m_label);
          break;
        case Tool::Pick: {
          const int f = m_view->pickFace(p);
          const int l = f >= 0 ? m_doc->faceLabels()[static_cast<std::size_t>(f)] : kUnlabelled;
          emit picked(f, l, m_doc->faceArea(f));
          m_dragging = false;
          break;
        }
        case Tool::Camera:
          break;
      }
    } else if (type == QEvent::MouseMove) {
      if (m_tool == Tool::Brush || m_tool == Tool::Eraser) {
        brushAlong(m_lastPos, p, paintLabel());
        m_lastPos = p;
      }
      if (m_tool == Tool::Segment) segmentAt(p, m_label);
      if (m_tool == Tool::Rectangle) m_band->setGeometry(QRect(m_pressPos.toPoint(), p.toPoint()).normalized());
      if (m_tool == Tool::Lasso) m_lasso.emplace_back(p.x() * r, p.y() * r);
    } else if (type == QEvent::MouseButtonRelease) {
      m_dragging = false;
      if (m_tool == Tool::Brush || m_tool == Tool::Eraser || m_tool == Tool::Segment) m_doc->endStroke();
      if (m_tool == Tool::Rectangle) {
        m_band->hide();
        ScreenRegion rect;
        rect.kind = ScreenRegion::Kind::Rectangle;
        rect.corner0 = {m_pressPos.x() * r, m_pressPos.y() * r};
        rect.corner1 = {p.x() * r, p.y() * r};
        regionSelect(rect, m_label);
      }
      if (m_tool == Tool::Lasso) {
        m_lasso.emplace_back(p.x() * r, p.y() * r);
        ScreenRegion poly;
        poly.kind = ScreenRegion::Kind::Polygon;
        poly.polygon = std::move(m_lasso);
        m_lasso.clear();
        regionSelect(poly, m_label);
      }
    }
  } catch (const std::exception& ex) {
    m_dragging = false;
    m_doc->endStroke();
    emit message(QString::fromUtf8(ex.what()));
  }
  return true;
}

}  // namespace partscope::app
