#include "label_palette.h"

#include <QColorDialog>
#include <QGridLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "label_document.h"
#include "mesh/labels.h"
#include "mesh/mesh.h"

namespace partscope::app {

namespace {
QIcon swatch(const Rgb& c) {
  QPixmap pm(16, 16);
  pm.fill(QColor(c[0], c[1], c[2]));
  QPainter(&pm).drawRect(0, 0, 15, 15);
  return QIcon(pm);
}
}  // namespace

LabelPalette::LabelPalette(LabelDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  m_list = new QListWidget(this);
  layout->addWidget(m_list);
  m_coverage = new QLabel(this);
  m_coverage->setObjectName("labelCoverage");
  m_coverage->setWordWrap(true);
  layout->addWidget(m_coverage);
  auto* buttons = new QGridLayout;  // 4 columns keep the dock narrow
  auto addButton = [&](const QString& text, const QString& tip, void (LabelPalette::*slot)()) {
    auto* b = new QToolButton(this);
    b->setText(text);
    b->setToolTip(tip);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);  // fill the cell: no gaps in the rows
    connect(b, &QToolButton::clicked, this, slot);
    const int i = buttons->count();
    buttons->addWidget(b, i / 4, i % 4);
    return b;
  };
  addButton(tr("Add"), tr("Add a label"), &LabelPalette::addLabel);
  addButton(tr("Rename"), tr("Rename the selected label"), &LabelPalette::renameCurrent);
  addButton(tr("Colour"), tr("Change the colour of the selected label"), &LabelPalette::recolourCurrent);
  addButton(tr("Merge"), tr("Merge the selected label into another"), &LabelPalette::mergeCurrent);
  addButton(tr("Delete"), tr("Delete the selected label (its faces become unlabelled)"), &LabelPalette::deleteCurrent);
  addButton(tr("Split"),
            tr("Give each piece of the selected label (faces joined by edges) a label of its own: the largest "
               "keeps the label, the others become \"<name> 2\", \"<name> 3\", ...; pieces under the share "
               "of Remove small pieces stay"),
            &LabelPalette::splitCurrent);
  m_lockButton =
      addButton(tr("Lock"),
                tr("Lock the selected label: painting, erasing, fills and Smooth boundary leave its faces alone "
                   "(painting with it still adds faces)"),
                &LabelPalette::toggleLockCurrent);
  m_lockButton->setObjectName("lockLabel");
  m_lockButton->setCheckable(true);
  m_hideButton =
      addButton(tr("Hide"),
                tr("Hide the selected label (H): its faces are neither drawn nor painted, so the faces behind them "
                   "can be reached; Shift+H shows only the selected label, View > Show all labels (Alt+H) shows "
                   "them again"),
                &LabelPalette::toggleHideCurrent);
  m_hideButton->setObjectName("hideLabel");
  m_hideButton->setCheckable(true);
  layout->addLayout(buttons);
  connect(m_list, &QListWidget::currentRowChanged, this, &LabelPalette::currentLabelChanged);
  connect(m_list, &QListWidget::itemDoubleClicked, this, &LabelPalette::renameCurrent);
  connect(doc, &LabelDocument::labelingChanged, this, &LabelPalette::refresh);
  connect(doc, &LabelDocument::meshReset, this, &LabelPalette::refresh);
  connect(doc, &LabelDocument::labelStatesChanged, this, &LabelPalette::refresh);
  connect(m_list, &QListWidget::currentRowChanged, this, &LabelPalette::showStateButtons);
  // Face counts follow painting, at most every 150 ms (a stroke sends an edit per mouse move).
  auto* counts = new QTimer(this);
  counts->setSingleShot(true);
  counts->setInterval(150);
  connect(counts, &QTimer::timeout, this, &LabelPalette::refresh);
  connect(doc, &LabelDocument::facesChanged, counts, [counts] {
    if (!counts->isActive()) counts->start();
  });
  refresh();
}

int LabelPalette::currentLabel() const { return m_list->currentRow(); }

QString LabelPalette::coverageText() const { return m_coverage->text(); }

void LabelPalette::setCurrentLabel(int label) {
  if (label >= 0 && label < m_list->count()) m_list->setCurrentRow(label);
}

void LabelPalette::refresh() {
  const int row = m_list->currentRow();
  m_list->blockSignals(true);
  m_list->clear();
  const Labeling& l = m_doc->labeling();
  // Faces and area per label and unlabelled (core; without the pieces, which this list does not show).
  const Mesh* mesh = m_doc->hasMesh() ? m_doc->mesh().get() : nullptr;
  LabelStatistics st;
  if (mesh && mesh->numFaces() == static_cast<int>(l.faceLabels.size()))
    st = computeLabelStatistics(*mesh, l, false);
  else
    st.labels.resize(static_cast<std::size_t>(l.numLabels()));  // no mesh: no faces
  const bool areasKnown = mesh && mesh->totalArea() > 0;
  const auto share = [&](double area) { return QString::number(100.0 * area / mesh->totalArea(), 'f', 1) + "%"; };
  for (int i = 0; i < l.numLabels(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const LabelStat& s = st.labels[k];
    const QString key = i < 9 ? QString("%1  ").arg(i + 1) : QString("   ");
    m_list->addItem(new QListWidgetItem(
        swatch(l.colours[k]),
        key + QString::fromStdString(l.names[k]) +
            (areasKnown ? QString("  (%1, %2)").arg(s.faces).arg(share(s.area)) : QString("  (%1)").arg(s.faces)) +
            (m_doc->isLabelLocked(i) ? tr("  locked") : QString()) +
            (m_doc->isLabelHidden(i) ? tr("  hidden") : QString())));
  }
  m_list->blockSignals(false);
  if (!mesh)
    m_coverage->clear();
  else if (st.unlabelledFaces == 0)
    m_coverage->setText(tr("Every face has a label"));
  else
    m_coverage->setText(tr("Unlabelled: %1 faces%2")
                            .arg(st.unlabelledFaces)
                            .arg(areasKnown ? tr(", %1 of the surface").arg(share(st.unlabelledArea)) : ""));
  m_list->setCurrentRow(std::clamp(row < 0 ? 0 : row, 0, std::max(0, l.numLabels() - 1)));
  showStateButtons(m_list->currentRow());
  emit currentLabelChanged(m_list->currentRow());
}

void LabelPalette::addLabel() {
  if (!m_doc->hasMesh()) return;
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Add label"), tr("Name:"), QLineEdit::Normal,
                                             tr("part%1").arg(m_doc->labeling().numLabels()), &ok);
  if (ok && !name.isEmpty()) setCurrentLabel(m_doc->addLabel(name));
}

void LabelPalette::renameCurrent() {
  const int l = currentLabel();
  if (l < 0) return;
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, tr("Rename label"), tr("Name:"), QLineEdit::Normal,
                            QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(l)]), &ok);
  if (ok && !name.isEmpty()) m_doc->renameLabel(l, name);
}

void LabelPalette::recolourCurrent() {
  const int l = currentLabel();
  if (l < 0) return;
  const Rgb c = m_doc->labeling().colours[static_cast<std::size_t>(l)];
  const QColor q = QColorDialog::getColor(QColor(c[0], c[1], c[2]), this, tr("Label colour"));
  if (q.isValid())
    m_doc->recolourLabel(l, Rgb{static_cast<std::uint8_t>(q.red()), static_cast<std::uint8_t>(q.green()),
                                static_cast<std::uint8_t>(q.blue())});
}

void LabelPalette::mergeCurrent() {
  const int l = currentLabel();
  if (l < 0 || m_doc->labeling().numLabels() < 2) return;
  QStringList names;
  for (const auto& n : m_doc->labeling().names) names << QString::fromStdString(n);
  bool ok = false;
  const QString into = QInputDialog::getItem(this, tr("Merge label"), tr("Merge %1 into:").arg(names[l]), names,
                                             l == 0 ? 1 : 0, false, &ok);
  const int target = names.indexOf(into);
  if (ok && target >= 0 && target != l) m_doc->mergeLabels(l, target);
}

void LabelPalette::splitCurrent() {
  const int l = currentLabel();
  if (l >= 0) emit splitRequested(l);
}

void LabelPalette::showStateButtons(int label) {
  m_lockButton->setChecked(m_doc->isLabelLocked(label));
  m_hideButton->setChecked(m_doc->isLabelHidden(label));
}

void LabelPalette::toggleLockCurrent() {
  const int l = currentLabel();
  if (l >= 0) m_doc->setLabelLocked(l, !m_doc->isLabelLocked(l));
  showStateButtons(l);
}

void LabelPalette::toggleHideCurrent() {
  const int l = currentLabel();
  if (l >= 0) m_doc->setLabelHidden(l, !m_doc->isLabelHidden(l));
  showStateButtons(l);
}

void LabelPalette::deleteCurrent() {
  const int l = currentLabel();
  if (l >= 0) m_doc->deleteLabel(l);
}

}  // namespace partscope::app
