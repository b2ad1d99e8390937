#include "stats_panel.h"

#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace lb {

namespace {

QString ratio(const std::optional<double>& v) {
  return v ? QString::number(*v, 'f', 3) : QStringLiteral("–");
}

void fillPoints(QTreeWidgetItem* parent, const PointMetrics& m, const ClassTable& classes) {
  for (const auto& [id, c] : m.perClass()) {
    auto* item = new QTreeWidgetItem(parent);
    item->setText(0, QString::fromStdString(classes.nameOf(id)));
    item->setText(1, QString::number(c.tp));
    item->setText(2, QString::number(c.fp));
    item->setText(3, QString::number(c.fn));
    item->setText(4, ratio(c.precision()));
    item->setText(5, ratio(c.recall()));
    item->setText(6, ratio(c.f1()));
    item->setText(7, ratio(c.iou()));
    for (int k = 1; k < 8; ++k) item->setTextAlignment(k, Qt::AlignRight | Qt::AlignVCenter);
  }
}

void fillObjects(QTreeWidgetItem* parent, const ObjectMetrics& m, const ClassTable& classes) {
  const auto add = [&](const QString& name, const ObjectCounts& o) {
    auto* item = new QTreeWidgetItem(parent);
    item->setText(0, name);
    item->setText(1, QString::number(o.tp));
    item->setText(2, QString::number(o.fp));
    item->setText(3, QString::number(o.fn));
    ClassCounts c{o.tp, o.fp, o.fn};
    item->setText(4, ratio(c.precision()));
    item->setText(5, ratio(c.recall()));
    item->setText(6, ratio(c.f1()));
    item->setToolTip(0, StatsPanel::tr("TP %1 % · FN (missed) %2 % · FP (wrong) %3 % of all objects")
                            .arg(ratio(o.tpPct()), ratio(o.fnPct()), ratio(o.fpPct())));
    for (int k = 1; k < 7; ++k) item->setTextAlignment(k, Qt::AlignRight | Qt::AlignVCenter);
  };
  for (const auto& [id, o] : m.perClass()) add(QString::fromStdString(classes.nameOf(id)), o);
  if (m.perClass().size() > 1) add(StatsPanel::tr("all"), m.total());
}

}  // namespace

StatsPanel::StatsPanel(QWidget* parent)
    : QWidget(parent),
      tree_(new QTreeWidget),
      summary_(new QLabel),
      scope_(new QLabel),
      scoreAll_(new QCheckBox(tr("Score all classes"))) {
  scoreAll_->setObjectName(QStringLiteral("scoreAllClasses"));
  scoreAll_->setToolTip(
      tr("Off: only the classes the plugin declares it predicts are scored, so objects of "
         "classes it never outputs are not counted as missed"));
  scope_->setObjectName(QStringLiteral("scoreScope"));
  scope_->setWordWrap(true);
  tree_->setObjectName(QStringLiteral("statsTree"));
  tree_->setColumnCount(8);
  tree_->setHeaderLabels(
      {tr("Class"), tr("TP"), tr("FP"), tr("FN"), tr("Precision"), tr("Recall"), tr("F1"), tr("IoU")});
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  summary_->setWordWrap(true);
  auto* reset = new QPushButton(tr("Reset Session"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(summary_);
  layout->addWidget(scope_);
  layout->addWidget(scoreAll_);
  layout->addWidget(tree_, 1);
  layout->addWidget(reset);
  connect(reset, &QPushButton::clicked, this, &StatsPanel::resetRequested);
  connect(scoreAll_, &QCheckBox::toggled, this, &StatsPanel::scoreAllClassesChanged);
  showEvaluation(nullptr, nullptr, ClassTable::builtin());
}

void StatsPanel::showEvaluation(const FrameEvaluation* frame, const Evaluator* session,
                                const ClassTable& classes) {
  tree_->clear();
  const auto section = [this](const QString& title, const char* key) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(0, title);
    item->setData(0, Qt::UserRole, QLatin1String(key));
    item->setFirstColumnSpanned(true);
    item->setExpanded(true);
    return item;
  };
  if (frame) {
    if (frame->pointsScored)
      fillPoints(section(tr("Frame %1 — points").arg(frame->frame), "frame points"), frame->points, classes);
    if (!frame->objects.empty())
      fillObjects(section(tr("Frame %1 — objects").arg(frame->frame), "frame objects"), frame->objects,
                  classes);
  }
  if (session && session->frameCount() > 0) {
    if (session->pointsScored())
      fillPoints(section(tr("Session (%1 frames) — points").arg(session->frameCount()), "session points"),
                 session->points(), classes);
    if (!session->objects().empty())
      fillObjects(section(tr("Session (%1 frames) — objects").arg(session->frameCount()), "session objects"),
                  session->objects(), classes);
  }
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) tree_->topLevelItem(i)->setExpanded(true);
  QStringList scored;
  if (session)
    for (uint16_t c : session->options().scoredClasses) scored << QString::fromStdString(classes.nameOf(c));
  scope_->setText(!session           ? QString()
                  : scored.isEmpty() ? tr("Scoring all classes")
                                     : tr("Scoring %1 (the classes %2 predicts)")
                                           .arg(scored.join(QStringLiteral(", ")),
                                                QString::fromStdString(session->plugin().id)));
  if (!frame)
    summary_->setText(tr("Nothing scored: the frame needs an algorithm result and labels."));
  else
    summary_->setText(tr("Frame %1: %2 points, %3 in the ROI, %4 detections")
                          .arg(frame->frame)
                          .arg(frame->pointCount)
                          .arg(frame->pointsInRoi)
                          .arg(frame->detections));
}

bool StatsPanel::scoreAllClasses() const {
  return scoreAll_->isChecked();
}

QTreeWidgetItem* StatsPanel::row(const QString& section, const QString& className) const {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* s = tree_->topLevelItem(i);
    if (s->data(0, Qt::UserRole).toString() != section) continue;
    for (int k = 0; k < s->childCount(); ++k)
      if (s->child(k)->text(0) == className) return s->child(k);
  }
  return nullptr;
}

}  // namespace lb
