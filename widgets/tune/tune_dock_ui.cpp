// The Tune dock's widgets: the sweep controls and the results (chart, table, preset and undo buttons).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "lidarbench/class_table.h"
#include "tune/tune_dock.h"
#include "tune/tune_plot.h"
#include "tune/tune_vary_row.h"

namespace lb {

namespace {
QLabel* buddyLabel(const QString& text, QWidget* buddy) {
  auto* label = new QLabel(text);
  label->setBuddy(buddy);
  return label;
}
}  // namespace

QWidget* TunePanel::buildControls() {
  auto* box = new QWidget;
  auto* form = new QFormLayout(box);
  form->setContentsMargins(0, 0, 0, 0);
  for (int i = 0; i < 2; ++i) {
    vary_[i] = new TuneVaryRow(i == 1);
    vary_[i]->setObjectName(QStringLiteral("tuneVary%1").arg(i + 1));
    form->addRow(buddyLabel(i == 0 ? tr("&Vary:") : tr("&And:"), vary_[i]->keyBox()), vary_[i]);
  }
  metric_ = new QComboBox;
  metric_->setObjectName(QStringLiteral("tuneMetric"));
  metric_->addItem(tr("Points F1"));
  metric_->addItem(tr("Points IoU"));
  metric_->addItem(tr("Objects accuracy TP / (TP + FN + FP)"));
  metric_->addItem(tr("Objects F1"));
  class_ = new QComboBox;
  class_->setObjectName(QStringLiteral("tuneClass"));
  for (const ClassInfo& c : ClassTable::builtin().classes())
    if (c.id != kUnlabeled) class_->addItem(QString::fromStdString(c.name), QString::fromStdString(c.name));
  auto* objective = new QHBoxLayout;
  objective->addWidget(metric_, 1);
  objective->addWidget(new QLabel(tr("of")));
  objective->addWidget(class_, 1);
  form->addRow(buddyLabel(tr("&Objective:"), metric_), objective);

  frames_ = new QComboBox;
  frames_->setObjectName(QStringLiteral("tuneFrames"));
  frames_->addItem(tr("Frame on screen"));
  frames_->addItem(tr("All frames of the source"));
  frames_->addItem(tr("Labeled frames of the session"));
  frameLimit_ = new QSpinBox;
  frameLimit_->setObjectName(QStringLiteral("tuneFrameLimit"));
  frameLimit_->setRange(1, 1000000);
  frameLimit_->setValue(20);
  frameLimit_->setPrefix(tr("at most "));
  frameLimit_->setToolTip(
      tr("Frames read from the source (all of a recording up to this; a simulator "
         "without a frame count needs it)"));
  auto* frames = new QHBoxLayout;
  frames->addWidget(frames_, 1);
  frames->addWidget(frameLimit_);
  form->addRow(buddyLabel(tr("&Frames:"), frames_), frames);
  connect(frames_, &QComboBox::currentIndexChanged, this,
          [this](int i) { frameLimit_->setEnabled(i == static_cast<int>(FrameChoice::Source)); });
  frames_->setCurrentIndex(static_cast<int>(FrameChoice::Source));

  search_ = new QComboBox;
  search_->setObjectName(QStringLiteral("tuneSearch"));
  search_->addItem(tr("Grid (every combination)"), QStringLiteral("grid"));
  search_->addItem(tr("Refine (grid, then halve the steps around the best)"), QStringLiteral("refine"));
  maxMs_ = new QDoubleSpinBox;
  maxMs_->setObjectName(QStringLiteral("tuneMaxMs"));
  maxMs_->setRange(0, 1e6);
  maxMs_->setDecimals(1);
  maxMs_->setSpecialValueText(tr("no time budget"));
  maxMs_->setSuffix(tr(" ms"));
  maxMs_->setToolTip(tr("Combinations slower than this (mean total per frame) cannot be the best"));
  auto* search = new QHBoxLayout;
  search->addWidget(search_, 1);
  search->addWidget(maxMs_);
  form->addRow(buddyLabel(tr("&Search:"), search_), search);
  roi_ = new QLineEdit;
  roi_->setObjectName(QStringLiteral("tuneRoi"));
  roi_->setPlaceholderText(tr("everything (e.g. channels>=6 or range:0-30)"));
  roi_->setToolTip(
      tr("Regions of interest as for --roi, separated by spaces (their intersection is scored)"));
  form->addRow(tr("&Region:"), roi_);

  run_ = new QPushButton(tr("&Run Sweep"));
  run_->setObjectName(QStringLiteral("tuneRun"));
  run_->setToolTip(tr("Run every combination on the frames (Enter)"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName(QStringLiteral("tuneCancel"));
  cancel_->setToolTip(tr("Stop the sweep; nothing is applied or written (Esc)"));
  progress_ = new QProgressBar;
  progress_->setObjectName(QStringLiteral("tuneProgress"));
  progress_->setFormat(tr("%v / %m"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  form->addRow(buttons);
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("tuneStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(status_);
  connect(run_, &QPushButton::clicked, this, &TunePanel::startSweep);
  connect(cancel_, &QPushButton::clicked, this, &TunePanel::cancelSweep);
  return box;
}

QWidget* TunePanel::buildResults() {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* split = new QSplitter(Qt::Horizontal);
  plot_ = new TunePlotView;
  plot_->setObjectName(QStringLiteral("tunePlot"));
  plot_->setToolTip(tr("Click a point or a cell to apply that combination"));
  table_ = new QTableWidget;
  table_->setObjectName(QStringLiteral("tuneTable"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->setToolTip(tr("Click a row to apply that combination to the Algorithm panel"));
  split->addWidget(plot_);
  split->addWidget(table_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  layout->addWidget(split, 1);

  savePreset_ = new QPushButton(tr("Save as &Preset…"));
  savePreset_->setObjectName(QStringLiteral("tuneSavePreset"));
  savePreset_->setToolTip(tr("Write the selected combination (else the best) as a preset YAML"));
  // Short buttons; the step they undo or redo is in the tooltip (and in the Edit menu).
  undoButton_ = new QToolButton;
  undoButton_->setObjectName(QStringLiteral("tuneUndo"));
  undoButton_->setText(tr("Undo"));
  redoButton_ = new QToolButton;
  redoButton_->setObjectName(QStringLiteral("tuneRedo"));
  redoButton_->setText(tr("Redo"));
  undoButton_->setEnabled(false);
  redoButton_->setEnabled(false);
  connect(undoButton_, &QToolButton::clicked, undo_, &QUndoStack::undo);
  connect(redoButton_, &QToolButton::clicked, undo_, &QUndoStack::redo);
  connect(undo_, &QUndoStack::canUndoChanged, undoButton_, &QToolButton::setEnabled);
  connect(undo_, &QUndoStack::canRedoChanged, redoButton_, &QToolButton::setEnabled);
  connect(undo_, &QUndoStack::undoTextChanged, undoButton_,
          [this](const QString& t) { undoButton_->setToolTip(tr("Undo %1 (Ctrl+Z)").arg(t)); });
  connect(undo_, &QUndoStack::redoTextChanged, redoButton_,
          [this](const QString& t) { redoButton_->setToolTip(tr("Redo %1 (Ctrl+Shift+Z)").arg(t)); });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(savePreset_);
  buttons->addStretch(1);
  buttons->addWidget(undoButton_);
  buttons->addWidget(redoButton_);
  layout->addLayout(buttons);

  connect(table_, &QTableWidget::cellClicked, this,
          [this](int row, int) { applyCombination(table_->item(row, 0)->data(Qt::UserRole).toLongLong()); });
  connect(table_, &QTableWidget::activated, this, [this](const QModelIndex& index) {
    applyCombination(table_->item(index.row(), 0)->data(Qt::UserRole).toLongLong());
  });
  connect(plot_, &TunePlotView::clicked, this, [this](double x, double y) {
    if (const auto c = results_.combinationAt(x, y)) applyCombination(*c);
  });
  connect(savePreset_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save preset"), QStringLiteral("best.yaml"),
                                                      tr("Presets (*.yaml)"));
    if (!path.isEmpty()) savePresetTo(path);
  });
  return box;
}

}  // namespace lb
