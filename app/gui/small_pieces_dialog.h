#pragma once
// Edit > Remove small pieces: the share of the surface under which a piece (edge-connected faces of
// one label) is small, whether small unlabelled holes fill, and a live count of what OK would change
// (the document's previewSmallPieces, run again shortly after each change of the settings).
#include <QDialog>
#include <QString>
#include <functional>

#include "mesh/label_cleanup.h"

class QComboBox;
class QDoubleSpinBox;
class QCheckBox;
class QLabel;
class QLineEdit;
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

// Tools > Remove small pieces in every shape: the same clean-up for every labelled shape of a folder
// (core cleanLabelledFolder, as `partscope-cli clean-labels DIR [RESULTDIR]`): which labels (the files
// beside the meshes or the last result), the share and the holes, and a new folder for the cleaned files
// (by default beside the labels' folder, "<folder>_clean"). OK refuses an output folder that would
// replace or shadow files, and says why.
class FolderSmallPiecesDialog : public QDialog {
  Q_OBJECT
 public:
  // resultFolder: the last result, offered (and chosen) when not empty.
  FolderSmallPiecesDialog(const QString& shapesFolder, const QString& resultFolder, double percent, bool fillHoles,
                          QWidget* parent = nullptr);
  QString labelsFolder() const;  // empty: the label files beside the meshes
  QString outputFolder() const;
  double percent() const;
  bool fillHoles() const;
  QComboBox* sourceBox() const { return m_source; }
  QLineEdit* outputBox() const { return m_output; }
  QDoubleSpinBox* shareBox() const { return m_share; }
  QString problemText() const;  // why OK did not accept the output folder (outputFolderProblem)
  void accept() override;

 private:
  QString defaultOutput() const;

  QString m_shapesFolder, m_resultFolder;
  QComboBox* m_source;
  QDoubleSpinBox* m_share;
  QCheckBox* m_fillHoles;
  QLineEdit* m_output;
  QLabel* m_problem;
  QString m_suggested;  // the default output last filled in; replaced when the source changes
};

}  // namespace partscope::app
