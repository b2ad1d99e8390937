#pragma once
// One sweep of the Tune dock on a worker thread: SweepRunner::run with a cancel flag; every finished
// combination is handed to the GUI thread (rowFinished) as it comes, then finished, canceled or failed.
// The job writes nothing (no work area): a canceled sweep leaves no file behind.
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "lidarbench/tune/sweep.h"

class QThread;

namespace lb {

class TuneJob : public QObject {
  Q_OBJECT

 public:
  using FrameLoader = std::function<tune::SweepFrames()>;
  // Validates the spec (SweepRunner's constructor: throws UsageError before anything runs). The frames
  // come from `loadFrames` on the worker thread (null: the runner reads the spec's sources).
  TuneJob(tune::SweepSpec spec, FrameLoader loadFrames, QObject* parent = nullptr);
  ~TuneJob() override;  // cancels and waits for the worker

  void start();
  void cancel();
  bool running() const { return running_; }
  const tune::SweepRunner& runner() const { return *runner_; }
  // After finished().
  const tune::SweepOutcome& outcome() const { return *outcome_; }
  bool hasOutcome() const { return outcome_.has_value(); }

 Q_SIGNALS:
  // GUI thread, in the order the combinations finish, in batches (whatever finished since the last
  // batch was taken, so a fast sweep cannot flood the event loop). Valid during the emission.
  void rowsFinished(const std::vector<lb::tune::SweepRow>& rows, qint64 done, qint64 total);
  void finished();
  void canceled();
  void failed(const QString& message);

 private:
  void work();      // worker thread
  void takeRows();  // GUI thread
  std::mutex pendingMutex_;
  std::vector<tune::SweepRow> pending_;
  int64_t done_ = 0, total_ = 0;
  std::unique_ptr<tune::SweepRunner> runner_;
  FrameLoader loadFrames_;
  std::optional<tune::SweepOutcome> outcome_;
  std::atomic<bool> cancel_{false};
  QThread* thread_ = nullptr;
  bool running_ = false;
};

}  // namespace lb
