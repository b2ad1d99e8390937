#pragma once
// Playback of the source on screen: the Playback menu (play/pause, ±1 frame, first, last), the timeline's
// buttons and slider, and the rules that keep labeling on the frame on screen: a recording (labeling
// material) opens paused on frame 0 (only live and simulated streams start playing), and while a label
// tool is active playback stays paused (starting playback returns to the navigate tool first).
#include <QObject>
#include <functional>

#include "lidarbench/frame_source.h"

class QAction;
class QMenu;

namespace lb {

class PipelineController;
class Timeline;

class PlaybackController : public QObject {
  Q_OBJECT

 public:
  PlaybackController(PipelineController* controller, Timeline* timeline, QObject* parent = nullptr);
  void installMenu(QMenu* menu);

  // Whether a newly opened source of `kind` starts playing.
  static bool playsOnOpen(FrameSource::Kind kind) { return kind != FrameSource::Kind::Recording; }

  void play();
  void pause();
  void togglePlay();
  void step(int delta);
  void first();
  void last();  // no-op when the source does not know its frame count
  bool playing() const;

  // Called before playback starts (the labeling part leaves its tool there).
  void setBeforePlay(std::function<void()> hook) { beforePlay_ = std::move(hook); }
  QAction* playAction() const { return play_; }

 Q_SIGNALS:
  void changed();  // play state or position requested: the window refreshes its panels

 private:
  PipelineController* controller_;
  Timeline* timeline_;
  QAction* play_ = nullptr;
  std::function<void()> beforePlay_;
};

}  // namespace lb
