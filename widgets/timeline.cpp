#include "timeline.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <optional>

namespace lb {

namespace {
QToolButton* button(QStyle* style, QStyle::StandardPixmap icon, const QString& tip, const char* name) {
  auto* b = new QToolButton;
  b->setIcon(style->standardIcon(icon));
  b->setToolTip(tip);
  b->setObjectName(QLatin1String(name));
  return b;
}
}  // namespace

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(4, 2, 4, 2);
  first_ = button(style(), QStyle::SP_MediaSkipBackward, tr("First frame (Ctrl+Home)"), "firstButton");
  back_ = button(style(), QStyle::SP_MediaSeekBackward, tr("Previous frame (Ctrl+Left)"), "stepBackButton");
  play_ = button(style(), QStyle::SP_MediaPlay, tr("Play / pause (Space)"), "playButton");
  forward_ = button(style(), QStyle::SP_MediaSeekForward, tr("Next frame (Ctrl+Right)"), "stepForwardButton");
  last_ = button(style(), QStyle::SP_MediaSkipForward, tr("Last frame (Ctrl+End)"), "lastButton");
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName(QStringLiteral("timelineSlider"));
  slider_->setRange(0, 0);
  slider_->setToolTip(tr("Scrub through the recording"));
  position_ = new QLabel(QStringLiteral("–"));
  position_->setObjectName(QStringLiteral("timelinePosition"));
  position_->setMinimumWidth(140);
  loop_ = new QCheckBox(tr("Loop"));
  rate_ = new QDoubleSpinBox;
  rate_->setRange(0.1, 200);
  rate_->setDecimals(1);
  rate_->setValue(10);
  rate_->setSuffix(tr(" fps"));
  rate_->setToolTip(tr("Playback rate in frames per second"));
  live_ = new QLabel;
  live_->setObjectName(QStringLiteral("liveCounters"));
  for (QWidget* w : std::initializer_list<QWidget*>{first_, back_, play_, forward_, last_}) h->addWidget(w);
  h->addWidget(slider_, 1);
  h->addWidget(position_);
  h->addWidget(loop_);
  h->addWidget(rate_);
  h->addWidget(live_);
  live_->hide();

  connect(play_, &QToolButton::clicked, this, [this] { Q_EMIT playRequested(!playing_); });
  connect(first_, &QToolButton::clicked, this, [this] { Q_EMIT seekRequested(0); });
  connect(back_, &QToolButton::clicked, this, [this] { Q_EMIT stepRequested(-1); });
  connect(forward_, &QToolButton::clicked, this, [this] { Q_EMIT stepRequested(1); });
  connect(last_, &QToolButton::clicked, this, &Timeline::lastRequested);
  connect(slider_, &QSlider::sliderMoved, this, [this](int v) { Q_EMIT seekRequested(v); });
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove) Q_EMIT seekRequested(slider_->sliderPosition());
  });
  connect(loop_, &QCheckBox::toggled, this, &Timeline::loopChanged);
  connect(rate_, &QDoubleSpinBox::valueChanged, this, &Timeline::rateChanged);
}

void Timeline::setStats(const PipelineStats& st) {
  playing_ = st.playing;
  live_source_ = st.live;
  count_ = st.frameCount;
  play_->setIcon(style()->standardIcon(st.playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  const bool seekable = !st.live;
  for (QWidget* w : std::initializer_list<QWidget*>{first_, back_, forward_}) w->setEnabled(seekable);
  last_->setEnabled(seekable && st.frameCount.has_value());
  slider_->setVisible(seekable);
  loop_->setVisible(seekable);
  rate_->setVisible(seekable);
  if (!rate_->hasFocus() && st.rate > 0) {
    const QSignalBlocker block(rate_);
    rate_->setValue(st.rate);
  }
  live_->setVisible(st.live);
  if (st.live) {
    QStringList parts;
    for (const auto& [name, value] : st.sourceCounters)
      parts << QStringLiteral("%1 %2").arg(QString::fromStdString(name)).arg(value);
    parts << tr("dropped (slow processing) %1").arg(st.dropped);
    live_->setText(parts.join(QStringLiteral(" · ")));
  }
  refreshPosition();
}

void Timeline::setShownFrame(int64_t index) {
  shown_ = index;
  refreshPosition();
}

void Timeline::clear() {
  shown_ = -1;
  count_.reset();
  refreshPosition();
}

QString Timeline::positionText() const {
  return position_->text();
}

void Timeline::refreshPosition() {
  if (shown_ < 0) {
    position_->setText(QStringLiteral("–"));
    return;
  }
  if (live_source_) {
    position_->setText(tr("frame %1").arg(shown_));
    return;
  }
  const int64_t count = count_.value_or(shown_ + 1);
  if (!slider_->isSliderDown()) {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, static_cast<int>(std::max<int64_t>(count - 1, 0)));
    slider_->setValue(static_cast<int>(shown_));
  }
  // The frame index (as in the dataset's file names) and its place among the frames, counted from 1.
  position_->setText(count_ ? tr("frame %1 · %2 / %3").arg(shown_).arg(shown_ + 1).arg(*count_)
                            : tr("frame %1 · %2 / ∞").arg(shown_).arg(shown_ + 1));
}

}  // namespace lb
