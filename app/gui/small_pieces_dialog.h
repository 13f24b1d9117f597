#pragma once
// Edit > Remove small pieces: the share of the surface under which a piece (edge-connected faces of
// one label) is small, whether small unlabelled holes fill, and a live count of what OK would change
// (the document's previewSmallPieces, run again shortly after each change of the settings).
#include <QDialog>
#include <QString>
#include <functional>

#include "mesh/label_cleanup.h"

class QDoubleSpinBox;
class QCheckBox;
class QLabel;
class QTimer;

namespace partscope::app {

class SmallPiecesDialog : public QDialog {
  Q_OBJECT
 public:
  // preview(share in [0, 1), fillHoles) -> what removing the small pieces would do.
  using Preview = std::function<SmallPieceResult(double, bool)>;
  SmallPiecesDialog(Preview preview, double meshArea, double percent, bool fillHoles, QWidget* parent = nullptr);
  double percent() const;  // of the mesh's area
  bool fillHoles() const;
  QDoubleSpinBox* shareBox() const { return m_share; }
  QCheckBox* fillHolesBox() const { return m_fillHoles; }
  QString previewText() const;
  // Runs the preview now (otherwise it runs 150 ms after the last change of the settings).
  void updatePreview();
  // The sentence the dialog (done = false) and the status bar (done = true) give for a result.
  static QString describe(const SmallPieceResult& r, double meshArea, bool done);

 private:
  Preview m_preview;
  double m_meshArea;
  QDoubleSpinBox* m_share;
  QCheckBox* m_fillHoles;
  QLabel* m_summary;
  QTimer* m_delay;
};

}  // namespace partscope::app
