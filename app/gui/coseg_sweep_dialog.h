#pragma once
// Tools > Co-segment dataset with "Try every L up to": one row per L of the range (core
// cosegmentLabelRange), to choose L by: the clusters made, how many are in fewer than half of the shapes,
// the models' fit, the agreement with the folder's label files when it has any, the time. "Show overview"
// opens the set overview of the chosen L's result (and makes it the last result).
#include <QDialog>
#include <QString>

#include "methods/coseg/coseg_output.h"

class QTableWidget;
class QPushButton;

namespace partscope::app {

class CosegSweepDialog : public QDialog {
  Q_OBJECT
 public:
  CosegSweepDialog(CosegSweepResult sweep, const QString& shapesFolder, QWidget* parent = nullptr);
  QTableWidget* table() const { return m_table; }
  QPushButton* overviewButton() const { return m_overview; }
  const CosegSweepResult& sweep() const { return m_sweep; }

 signals:
  // The result of one L chosen: its folder (outDir/L<L>).
  void showOverview(const QString& shapesFolder, const QString& resultFolder);

 private:
  CosegSweepResult m_sweep;
  QString m_shapesFolder;
  QTableWidget* m_table;
  QPushButton* m_overview;
};

}  // namespace partscope::app
