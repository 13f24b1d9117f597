#pragma once
// LabelPalette: the label list of a LabelDocument (colour swatch, name, face count) with add,
// rename, recolour, merge and delete; the selected row is the current painting label.
#include <QWidget>

class QListWidget;

namespace partscope::app {
class LabelDocument;

class LabelPalette : public QWidget {
  Q_OBJECT
 public:
  LabelPalette(LabelDocument* doc, QWidget* parent = nullptr);
  int currentLabel() const;
  void setCurrentLabel(int label);  // no-op when out of range

 signals:
  void currentLabelChanged(int label);

 public slots:
  void refresh();
  void addLabel();
  void renameCurrent();
  void recolourCurrent();
  void mergeCurrent();
  void deleteCurrent();

 private:
  LabelDocument* m_doc;
  QListWidget* m_list;
};

}  // namespace partscope::app
