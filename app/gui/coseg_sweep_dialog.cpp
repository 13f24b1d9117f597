#include "coseg_sweep_dialog.h"

#include <QDir>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace partscope::app {

CosegSweepDialog::CosegSweepDialog(CosegSweepResult sweep, const QString& shapesFolder, QWidget* parent)
    : QDialog(parent), m_sweep(std::move(sweep)), m_shapesFolder(shapesFolder) {
  setWindowTitle(tr("Co-segmentation for every L"));
  setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(this);
  bool scored = false;
  for (const CosegSweepRun& r : m_sweep.runs) scored = scored || r.scored > 0;
  auto* intro =
      new QLabel(tr("One result per L in %1. A cluster found in fewer than half of the shapes suggests "
                    "that L is above the parts the set shares. Choose a row and show its overview.")
                     .arg(QDir::toNativeSeparators(QString::fromStdString(m_sweep.table.parent_path().string()))),
                 this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  QStringList headers{tr("L"),
                      tr("clusters"),
                      tr("in < half of the shapes"),
                      tr("fit (log-likelihood)"),
                      tr("cluster sizes (segments)"),
                      tr("seconds")};
  if (scored) headers.insert(4, tr("agreement with label files"));
  m_table = new QTableWidget(static_cast<int>(m_sweep.runs.size()), static_cast<int>(headers.size()), this);
  m_table->setHorizontalHeaderLabels(headers);
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int row = 0; row < static_cast<int>(m_sweep.runs.size()); ++row) {
    const CosegSweepRun& r = m_sweep.runs[static_cast<std::size_t>(row)];
    QStringList sizes;
    for (int c : r.clusterSizes) sizes << QString::number(c);
    QStringList cells{QString::number(r.labelsRequested),
                      QString::number(r.labels),
                      QString::number(r.rareClusters),
                      QString::number(r.modelLogLikelihood, 'f', 4),
                      sizes.join(' '),
                      QString::number(r.seconds, 'f', 2)};
    if (scored)
      cells.insert(
          4, r.scored > 0 ? tr("%1% (%2 shapes)").arg(100.0 * r.refinedAgreement, 0, 'f', 1).arg(r.scored) : QString());
    for (int col = 0; col < cells.size(); ++col) m_table->setItem(row, col, new QTableWidgetItem(cells[col]));
  }
  m_table->resizeColumnsToContents();
  m_table->horizontalHeader()->setStretchLastSection(true);
  if (!m_sweep.runs.empty()) m_table->selectRow(0);
  layout->addWidget(m_table, 1);
  auto* buttons = new QHBoxLayout;
  m_overview = new QPushButton(tr("Show overview"), this);
  buttons->addWidget(m_overview);
  buttons->addStretch(1);
  auto* close = new QPushButton(tr("Close"), this);
  buttons->addWidget(close);
  layout->addLayout(buttons);
  auto show = [this] {
    const int row = m_table->currentRow();
    if (row < 0 || row >= static_cast<int>(m_sweep.runs.size())) return;
    emit showOverview(m_shapesFolder,
                      QString::fromStdString(m_sweep.runs[static_cast<std::size_t>(row)].folder.string()));
  };
  connect(m_overview, &QPushButton::clicked, this, show);
  connect(m_table, &QTableWidget::cellDoubleClicked, this, show);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  resize(920, 320);
}

}  // namespace partscope::app
