#include "timing_panel.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace lb {

namespace {
QString ms(double v) {
  return QString::number(v, 'f', 2);
}
}  // namespace

TimingPanel::TimingPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, 6);
  table_->setObjectName(QStringLiteral("timingTable"));
  table_->setHorizontalHeaderLabels(
      {tr("Stage"), tr("Last (ms)"), tr("Min"), tr("Max"), tr("Mean"), tr("Std")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->setWordWrap(false);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(table_);
  auto* row = new QHBoxLayout;
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("timingSummary"));
  summary_->setWordWrap(true);
  auto* reset = new QPushButton(tr("Reset statistics"));
  row->addWidget(summary_, 1);
  row->addWidget(reset);
  layout->addLayout(row);
  connect(reset, &QPushButton::clicked, this, &TimingPanel::resetRequested);
}

void TimingPanel::update(const TimingStats& stats, const Result* last, const PipelineStats& pipeline) {
  const auto& stages = stats.stages();
  table_->setRowCount(static_cast<int>(stages.size()) + 1);
  const auto put = [&](int r, int c, const QString& text) {
    auto* item = table_->item(r, c);
    if (!item) {
      item = new QTableWidgetItem;
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
    item->setText(text);
  };
  for (size_t i = 0; i < stages.size(); ++i) {
    const int r = static_cast<int>(i);
    const auto& s = stages[i];
    put(r, 0, QCoreApplication::translate("lb::Stage", stats.labelOf(s.id).c_str()));
    QString lastMs = QStringLiteral("–");
    if (last)
      for (const StageTiming& t : last->timing)
        if (t.id == s.id) lastMs = ms(t.ns / 1e6);
    put(r, 1, lastMs);
    put(r, 2, ms(s.ms.min()));
    put(r, 3, ms(s.ms.max()));
    put(r, 4, ms(s.ms.mean()));
    put(r, 5, ms(s.ms.std()));
  }
  const int t = static_cast<int>(stages.size());
  const auto& total = stats.total();
  put(t, 0, tr("Total"));
  put(t, 1, last ? ms(last->totalNs() / 1e6) : QStringLiteral("–"));
  put(t, 2, ms(total.min()));
  put(t, 3, ms(total.max()));
  put(t, 4, ms(total.mean()));
  put(t, 5, ms(total.std()));
  QFont bold = table_->font();
  bold.setBold(true);
  for (int c = 0; c < 6; ++c) table_->item(t, c)->setFont(bold);
  table_->item(t, 0)->setToolTip(
      tr("Wall time of the whole algorithm call; \"Other\" is the part outside the named stages."));
  summary_->setText(tr("%1 frames timed · %2 read · %3 dropped (processing slower than the source)")
                        .arg(stats.frames())
                        .arg(pipeline.read)
                        .arg(pipeline.dropped));
}

}  // namespace lb
