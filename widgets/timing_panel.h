#pragma once
// Timing panel: per-stage time of the last frame and the session's min / max / mean / std (the "other" row
// is the time outside the named stages), the total (the whole call's wall time),
// and the frames dropped because processing was slower than the source.
#include <QWidget>

#include "lidarbench/eval/timing_stats.h"
#include "lidarbench/pipeline/pipeline.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace lb {

class TimingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimingPanel(QWidget* parent = nullptr);
  void update(const TimingStats& stats, const Result* last, const PipelineStats& pipeline);
  QTableWidget* table() const { return table_; }

 Q_SIGNALS:
  void resetRequested();

 private:
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace lb
