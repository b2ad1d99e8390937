#pragma once
// Timeline for recordings and the simulator: first / step back / play-pause / step forward / last, scrub,
// loop, rate. The position shows the frame on screen (setShownFrame), the same number the status bar and
// the statistics show, and its place in the source ("frame 4 · 5 / 12"). For live sources it shows the
// received, decoded and dropped counts instead.
#include <QWidget>

#include "lidarbench/pipeline/pipeline.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QToolButton;

namespace lb {

class Timeline : public QWidget {
  Q_OBJECT

 public:
  explicit Timeline(QWidget* parent = nullptr);
  void setStats(const PipelineStats& stats);
  // The index of the frame on screen (-1 = none): the slider and the position follow it.
  void setShownFrame(int64_t index);
  // No source on screen: the position shows a dash and the controls are off.
  void clear();
  QSlider* slider() const { return slider_; }
  QLabel* position() const { return position_; }
  QString positionText() const;

 Q_SIGNALS:
  void playRequested(bool play);
  void stepRequested(int delta);
  void seekRequested(qint64 index);
  void lastRequested();
  void loopChanged(bool loop);
  void rateChanged(double framesPerSecond);

 private:
  void refreshPosition();
  QToolButton* first_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* play_ = nullptr;
  QToolButton* forward_ = nullptr;
  QToolButton* last_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_ = nullptr;
  QCheckBox* loop_ = nullptr;
  QDoubleSpinBox* rate_ = nullptr;
  QLabel* live_ = nullptr;
  bool playing_ = false;
  bool live_source_ = false;
  int64_t shown_ = -1;
  std::optional<int64_t> count_;
};

}  // namespace lb
