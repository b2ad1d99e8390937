#pragma once
// What an algorithm gets besides the frame: a stage timer, a cancellation flag, the sensor.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/sensor.h"

namespace lb {

// The id and English label of the row for the time a call spends outside the plugin's named stages (the
// whole call's wall time minus the sum of its stages); runAlgorithm adds it to every result, so a plugin must
// not name a stage "other".
inline constexpr const char* kOtherStageId = "other";
inline constexpr const char* kOtherStageLabel = "Other (outside named stages)";
class StageCache;

struct StageTiming {
  std::string id;
  int64_t ns = 0;
};

class RunContext {
 public:
  // RAII: measures from construction to destruction on the steady clock and records it under `id`.
  class StageScope {
   public:
    StageScope(RunContext& ctx, std::string id);
    ~StageScope();
    StageScope(const StageScope&) = delete;
    StageScope& operator=(const StageScope&) = delete;

   private:
    RunContext& ctx_;
    std::string id_;
    std::chrono::steady_clock::time_point start_;
  };

  RunContext() = default;
  explicit RunContext(const std::atomic<bool>* cancelFlag) : cancel_(cancelFlag) {}

  [[nodiscard]] StageScope stage(std::string id) { return StageScope(*this, std::move(id)); }
  // Adds to an existing stage's time when the id repeats (e.g. a stage run per layer).
  void record(const std::string& id, int64_t ns);
  const std::vector<StageTiming>& timings() const { return timings_; }
  void clearTimings() { timings_.clear(); }

  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  // Throws lb::Cancelled when cancelled; algorithms call it between stages.
  void checkCancelled() const;

  const std::optional<SensorSetup>& sensor() const { return sensor_; }
  void setSensor(std::optional<SensorSetup> s) { sensor_ = std::move(s); }

  // A sweep's cache of stage outputs (null outside a sweep) and the frame's slot in it: the same slot
  // means the same frame, so a stage whose keys did not change may reuse its output.
  StageCache* stageCache() const { return stageCache_; }
  int64_t frameSlot() const { return frameSlot_; }
  void setStageCache(StageCache* cache, int64_t frameSlot) {
    stageCache_ = cache;
    frameSlot_ = frameSlot;
  }

 private:
  const std::atomic<bool>* cancel_ = nullptr;
  std::optional<SensorSetup> sensor_;
  std::vector<StageTiming> timings_;
  StageCache* stageCache_ = nullptr;
  int64_t frameSlot_ = -1;
};

}  // namespace lb
