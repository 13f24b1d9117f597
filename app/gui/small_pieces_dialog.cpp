#include "small_pieces_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "util/errors.h"

namespace partscope::app {

SmallPiecesDialog::SmallPiecesDialog(Preview preview, double meshArea, double percent, bool fillHoles, QWidget* parent)
    : QDialog(parent),
      m_preview(std::move(preview)),
      m_meshArea(meshArea),
      m_share(new QDoubleSpinBox(this)),
      m_fillHoles(new QCheckBox(tr("Fill small unlabelled holes"), this)),
      m_summary(new QLabel(this)),
      m_delay(new QTimer(this)) {
  setWindowTitle(tr("Remove small pieces"));
  setObjectName("smallPiecesDialog");
  m_share->setObjectName("smallPiecesShare");
  m_fillHoles->setObjectName("smallPiecesFillHoles");
  m_summary->setObjectName("smallPiecesPreview");
  m_share->setRange(0.01, 20.0);
  m_share->setDecimals(2);
  m_share->setSingleStep(0.1);
  m_share->setSuffix(tr(" % of the surface"));
  m_share->setValue(percent);
  m_share->setToolTip(
      tr("A piece (faces of one label joined by edges) smaller than this takes the label it shares "
         "the longest boundary with"));
  m_fillHoles->setChecked(fillHoles);
  m_fillHoles->setToolTip(tr("Small pieces of unlabelled faces take the label around them too"));
  m_summary->setWordWrap(true);
  m_summary->setMinimumWidth(380);
  auto* form = new QFormLayout;
  form->addRow(tr("Pieces smaller than:"), m_share);
  form->addRow(QString(), m_fillHoles);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Locked and hidden labels keep their pieces; no piece takes a hidden label. "
                                  "Labelled faces never become unlabelled."),
                               this));
  layout->addWidget(m_summary);
  layout->addWidget(buttons);
  // The preview is a full pass over the mesh (measured in docs/RESULTS.md): run it once the value
  // stops changing, not on every step of the spin box.
  m_delay->setSingleShot(true);
  m_delay->setInterval(150);
  connect(m_delay, &QTimer::timeout, this, &SmallPiecesDialog::updatePreview);
  connect(m_share, &QDoubleSpinBox::valueChanged, m_delay, qOverload<>(&QTimer::start));
  connect(m_fillHoles, &QCheckBox::toggled, m_delay, qOverload<>(&QTimer::start));
  updatePreview();
}

double SmallPiecesDialog::percent() const { return m_share->value(); }
bool SmallPiecesDialog::fillHoles() const { return m_fillHoles->isChecked(); }
QString SmallPiecesDialog::previewText() const { return m_summary->text(); }

void SmallPiecesDialog::updatePreview() {
  m_delay->stop();
  try {
    const SmallPieceResult r = m_preview(percent() / 100.0, fillHoles());
    m_summary->setText(describe(r, m_meshArea, false));
  } catch (const Error& e) {
    m_summary->setText(QString::fromStdString(e.what()));
  }
}

QString SmallPiecesDialog::describe(const SmallPieceResult& r, double meshArea, bool done) {
  const auto count = [](int n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(QString::fromLatin1(n == 1 ? one : many));
  };
  QString text;
  if (r.piecesRemoved == 0) {
    text = done ? tr("Remove small pieces: no piece changed") : tr("No piece would change");
  } else {
    const QString area =
        meshArea > 0.0 ? tr(", %1% of the area").arg(100.0 * r.changedArea / meshArea, 0, 'f', 2) : QString();
    text = (done ? tr("Remove small pieces: %1 took the label around them") : tr("%1 would take the label around them"))
               .arg(count(r.piecesRemoved, "piece", "pieces")) +
           tr(" (%1%2); %3 %4")
               .arg(count(r.changedFaces, "face", "faces"), area, count(r.piecesAfter, "piece", "pieces"),
                    done ? tr("now") : tr("after"));
  }
  if (r.smallPiecesLeft > 0)
    text += tr("; %1 (locked, hidden, unlabelled, or without a labelled neighbour)")
                .arg(count(r.smallPiecesLeft, "small piece stays", "small pieces stay"));
  return text;
}

}  // namespace partscope::app
