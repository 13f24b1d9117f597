#pragma once
// LabelPalette: the label list of a LabelDocument (colour swatch, name, faces and share of the surface) with add,
// rename, recolour, merge, split, delete, lock and hide, and a line under it saying how much of the surface has no
// label yet; the selected row is the current painting label.
#include <QWidget>

class QLabel;
class QListWidget;
class QToolButton;

namespace partscope::app {
class LabelDocument;

class LabelPalette : public QWidget {
  Q_OBJECT
 public:
  LabelPalette(LabelDocument* doc, QWidget* parent = nullptr);
  int currentLabel() const;
  void setCurrentLabel(int label);  // no-op when out of range
  // The line under the list: "Unlabelled: N faces, P% of the surface", or that every face has a label.
  QString coverageText() const;

 signals:
  void currentLabelChanged(int label);
  // Split: the window splits the label into its pieces (MainWindow::splitLabel), with the share under which
  // a piece is small.
  void splitRequested(int label);

 public slots:
  void refresh();
  void addLabel();
  void renameCurrent();
  void recolourCurrent();
  void mergeCurrent();
  void deleteCurrent();
  void splitCurrent();
  // Locks / unlocks the selected label (LabelDocument::setLabelLocked: the painting tools and
  // Smooth boundary leave its faces alone); a locked label's row says "locked".
  void toggleLockCurrent();
  // Hides / shows the selected label (LabelDocument::setLabelHidden: the view neither draws nor picks
  // its faces, and no tool changes them); a hidden label's row says "hidden".
  void toggleHideCurrent();

 private:
  void showStateButtons(int label);  // Lock and Hide show the label's states

  LabelDocument* m_doc;
  QListWidget* m_list;
  QToolButton* m_lockButton = nullptr;
  QToolButton* m_hideButton = nullptr;
  QLabel* m_coverage = nullptr;
};

}  // namespace partscope::app
