#include "tune/tune_job.h"

#include <QThread>
#include <exception>

#include "lidarbench/error.h"

namespace lb {

TuneJob::TuneJob(tune::SweepSpec spec, FrameLoader loadFrames, QObject* parent)
    : QObject(parent),
      runner_(std::make_unique<tune::SweepRunner>(std::move(spec))),
      loadFrames_(std::move(loadFrames)) {}

TuneJob::~TuneJob() {
  cancel_ = true;
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
}

void TuneJob::start() {
  if (running_ || thread_) return;
  running_ = true;
  thread_ = QThread::create([this] { work(); });
  thread_->start();
}

void TuneJob::cancel() {
  cancel_ = true;
}

void TuneJob::work() {
  // Results reach the GUI thread as queued calls on `this`: dropped if the job is gone by then.
  const auto post = [this](auto f) { QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection); };
  try {
    if (loadFrames_) runner_->setFrames(loadFrames_());
    if (cancel_) throw Cancelled();
    tune::SweepOutcome outcome = runner_->run(
        [&](const tune::SweepProgress& p) {
          if (!p.row) return;
          std::lock_guard lock(pendingMutex_);
          const bool first = pending_.empty();
          pending_.push_back(*p.row);
          done_ = p.done, total_ = p.total;
          if (first) post([this] { takeRows(); });
        },
        &cancel_);
    post([this, o = std::move(outcome)]() mutable {
      takeRows();
      running_ = false;
      outcome_ = std::move(o);
      Q_EMIT finished();
    });
  } catch (const Cancelled&) {
    post([this] {
      takeRows();
      running_ = false;
      Q_EMIT canceled();
    });
  } catch (const std::exception& e) {
    if (cancel_) {
      post([this] {
        takeRows();
        running_ = false;
        Q_EMIT canceled();
      });
      return;
    }
    post([this, message = QString::fromUtf8(e.what())] {
      running_ = false;
      Q_EMIT failed(message);
    });
  }
}

void TuneJob::takeRows() {
  std::vector<tune::SweepRow> rows;
  int64_t done = 0, total = 0;
  {
    std::lock_guard lock(pendingMutex_);
    rows.swap(pending_);
    done = done_, total = total_;
  }
  if (!rows.empty()) Q_EMIT rowsFinished(rows, done, total);
}

}  // namespace lb
