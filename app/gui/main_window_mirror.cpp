#include <QAction>
#include <QLabel>
#include <any>
#include <cmath>
#include <utility>

#include "job_runner.h"
#include "label_document.h"
#include "main_window.h"
#include "tool_controller.h"

namespace partscope::app {

// MainWindow: mirror painting and mirroring the labels of one side to the other (core geometry/mirror.h). The
// rest: main_window.cpp.

namespace {
struct MirrorJobResult {
  MirrorPlaneResult plane;
  std::vector<int> map;
};
}  // namespace

void MainWindow::withMirror(std::function<void()> then) {
  if (!m_doc->hasMesh()) return;
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  if (m_mirrorMesh == mesh) {
    then();
    return;
  }
  m_jobs->start(
      QStringLiteral("mirror"),
      [mesh, start = m_mirrorStart, given = m_mirrorGiven](const RunControl& c) {
        MirrorPlaneOptions o;
        o.start = start;
        o.given = given;
        MirrorJobResult r;
        r.plane = findMirrorPlane(*mesh, o, c.sub(0.0, 0.5));
        r.map = mirrorFaceMap(*mesh, r.plane.plane, MirrorLabelOptions{}.maxDistance, c.sub(0.5, 1.0));
        return std::any(std::move(r));
      },
      [this, mesh, then = std::move(then)](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        auto r = std::any_cast<MirrorJobResult>(std::move(result));
        m_mirrorMesh = mesh;
        m_mirrorPlane = r.plane;
        m_mirrorMap = std::move(r.map);
        // Painting ticked while this job superseded the one it started: it is on from now as well.
        if (m_mirrorPaintAction->isChecked()) {
          m_tools->setMirrorFaces(m_mirrorMap);
          m_view->setMirrorPlane(m_mirrorPlane.plane.normal, m_mirrorPlane.plane.offset);
        }
        then();
      },
      [this](std::exception_ptr) { m_mirrorPaintAction->setChecked(false); });  // the message box: failed()
}

QString MainWindow::mirrorPlaneText() const {
  const MirrorPlane& p = m_mirrorPlane.plane;
  QString text = tr("the plane %1 x %2 %3 y %4 %5 z = %6, about which %7% of the surface mirrors onto the surface")
                     .arg(p.normal.x(), 0, 'g', 3)
                     .arg(p.normal.y() < 0 ? "-" : "+")
                     .arg(std::abs(p.normal.y()), 0, 'g', 3)
                     .arg(p.normal.z() < 0 ? "-" : "+")
                     .arg(std::abs(p.normal.z()), 0, 'g', 3)
                     .arg(p.offset, 0, 'g', 4)
                     .arg(100.0 * m_mirrorPlane.matchedShare, 0, 'f', 1);
  if (m_mirrorPlane.matchedShare < 0.8) text += tr(" (the shape is far from symmetric: check what is mirrored)");
  return text;
}

const MirrorPlaneResult* MainWindow::mirrorPlane() const {
  return m_mirrorMesh && m_mirrorMesh == m_doc->mesh() ? &m_mirrorPlane : nullptr;
}

bool MainWindow::mirrorPainting() const { return m_mirrorPaintAction->isChecked() && m_tools->mirroring(); }

void MainWindow::setMirrorPainting(bool on) {
  if (m_mirrorPaintAction->isChecked() != on) {
    m_mirrorPaintAction->setChecked(on);  // toggled() comes back here
    return;
  }
  if (!on) {
    m_jobs->cancel(QStringLiteral("mirror"));
    m_tools->setMirrorFaces({});
    m_view->clearMirrorPlane();
    m_statusText->setText(tr("Mirror painting off"));
    return;
  }
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Mirror painting: open a mesh first"));
    m_mirrorPaintAction->setChecked(false);
    return;
  }
  withMirror([this] {
    if (!m_mirrorPaintAction->isChecked()) return;
    m_tools->setMirrorFaces(m_mirrorMap);
    m_view->setMirrorPlane(m_mirrorPlane.plane.normal, m_mirrorPlane.plane.offset);
    m_statusText->setText(
        tr("Mirror painting about %1 (drawn in blue): what you label on one side is labelled on the other "
           "(left and right swapped in the label names)")
            .arg(mirrorPlaneText()));
  });
}

bool MainWindow::setMirrorPlaneStart(MirrorPlaneStart start) {
  if (start == MirrorPlaneStart::Given) {
    const int n = m_doc->hasMesh() ? m_doc->mesh()->numFaces() : 0;
    if (m_pickedFace < 0 || m_previousPickedFace < 0 || m_pickedFace >= n || m_previousPickedFace >= n ||
        m_pickedFace == m_previousPickedFace) {
      m_statusText->setText(tr("Mirror plane: pick two faces with the Pick tool first, one on each side"));
      for (int k = 0; k < m_mirrorStartActions.size(); ++k)
        m_mirrorStartActions[k]->setChecked(k == static_cast<int>(m_mirrorStart));
      return false;
    }
    const Mesh& m = *m_doc->mesh();
    m_mirrorGiven = bisectingPlane(m.faceCentroids().row(m_previousPickedFace).transpose(),
                                   m.faceCentroids().row(m_pickedFace).transpose());
  }
  m_mirrorStart = start;
  for (int k = 0; k < m_mirrorStartActions.size(); ++k)
    m_mirrorStartActions[k]->setChecked(k == static_cast<int>(start));
  m_mirrorMesh.reset();  // computed again, from the new start, when next needed
  m_mirrorMap.clear();
  if (m_mirrorPaintAction->isChecked()) setMirrorPainting(true);
  return true;
}

void MainWindow::mirrorLabelsCommand() {
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Mirror labels: open a mesh first"));
    return;
  }
  withMirror([this] {
    MirrorLabelReport r;
    try {
      r = m_doc->mirrorLabels(m_mirrorPlane.plane);
    } catch (const std::exception& e) {
      reportFailure(tr("Mirror labels"), e);
      return;
    }
    QString text = tr("Mirrored the labels of the %1 side about %2: %3 faces changed (one undo step)")
                       .arg(r.fromSide > 0 ? tr("positive") : tr("negative"))
                       .arg(mirrorPlaneText())
                       .arg(r.changedFaces);
    for (const auto& [a, b] : r.swaps)
      text += tr("; %1 became %2").arg(QString::fromStdString(a), QString::fromStdString(b));
    if (r.unmatchedFaces > 0) text += tr("; %1 faces have no mirror image and stay as they were").arg(r.unmatchedFaces);
    if (const int kept = m_doc->facesLeftAlone(); kept > 0)
      text += tr("; %1 faces of locked or hidden labels left as they were").arg(kept);
    m_statusText->setText(text);
  });
}

}  // namespace partscope::app
