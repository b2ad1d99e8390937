#include "playback_controller.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>

#include "pipeline_controller.h"
#include "timeline.h"

namespace lb {

PlaybackController::PlaybackController(PipelineController* controller, Timeline* timeline, QObject* parent)
    : QObject(parent), controller_(controller), timeline_(timeline) {
  connect(timeline_, &Timeline::playRequested, this, [this](bool on) { on ? play() : pause(); });
  connect(timeline_, &Timeline::stepRequested, this, &PlaybackController::step);
  connect(timeline_, &Timeline::seekRequested, this, [this](qint64 i) {
    pause();
    controller_->pipeline().seek(i);
  });
  connect(timeline_, &Timeline::lastRequested, this, &PlaybackController::last);
  connect(timeline_, &Timeline::loopChanged, this, [this](bool l) { controller_->pipeline().setLoop(l); });
  connect(timeline_, &Timeline::rateChanged, this, [this](double r) { controller_->pipeline().setRate(r); });
}

void PlaybackController::installMenu(QMenu* menu) {
  play_ = menu->addAction(tr("&Play / Pause"), this, &PlaybackController::togglePlay);
  play_->setShortcut(QKeySequence(Qt::Key_Space));
  menu->addAction(tr("&Next Frame"), this, [this] { step(1); })->setShortcut(QKeySequence(tr("Ctrl+Right")));
  menu->addAction(tr("P&revious Frame"), this, [this] { step(-1); })
      ->setShortcut(QKeySequence(tr("Ctrl+Left")));
  menu->addAction(tr("&First Frame"), this, &PlaybackController::first)
      ->setShortcut(QKeySequence(tr("Ctrl+Home")));
  menu->addAction(tr("&Last Frame"), this, &PlaybackController::last)
      ->setShortcut(QKeySequence(tr("Ctrl+End")));
}

bool PlaybackController::playing() const {
  return controller_->stats().playing;
}

void PlaybackController::play() {
  if (beforePlay_) beforePlay_();
  controller_->pipeline().play();
  Q_EMIT changed();
}

void PlaybackController::pause() {
  controller_->pipeline().pause();
  Q_EMIT changed();
}

void PlaybackController::togglePlay() {
  playing() ? pause() : play();
}

void PlaybackController::step(int delta) {
  controller_->pipeline().pause();  // a step means "this frame": no playback running on after it
  controller_->pipeline().step(delta);
  Q_EMIT changed();
}

void PlaybackController::first() {
  controller_->pipeline().pause();
  controller_->pipeline().seek(0);
  Q_EMIT changed();
}

void PlaybackController::last() {
  const auto count = controller_->stats().frameCount;
  if (!count || *count <= 0) return;
  controller_->pipeline().pause();
  controller_->pipeline().seek(*count - 1);
  Q_EMIT changed();
}

}  // namespace lb
