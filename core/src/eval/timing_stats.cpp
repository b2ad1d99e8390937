#include "lidarbench/eval/timing_stats.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <QtGlobal>

#include "lidarbench/util/json_writer.h"

namespace lb {

// For lupdate: the "other" row's label is translated in the lb::Stage context like the plugins' stages.
[[maybe_unused]] static const char* const kOtherLabelSource =
    QT_TRANSLATE_NOOP("lb::Stage", "Other (outside named stages)");

void RunningStats::add(double v) {
  ++n_;
  min_ = std::min(min_, v);
  max_ = std::max(max_, v);
  const double delta = v - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (v - mean_);
}

void RunningStats::merge(const RunningStats& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  const int64_t n = n_ + other.n_;
  const double na = static_cast<double>(n_), nb = static_cast<double>(other.n_), nd = static_cast<double>(n);
  const double delta = other.mean_ - mean_;
  mean_ += delta * nb / nd;
  m2_ += other.m2_ + delta * delta * na * nb / nd;
  n_ = n;
  min_ = std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
}

RunningStats::State RunningStats::state() const {
  return {n_, mean_, m2_, min(), max()};
}

RunningStats RunningStats::fromState(const State& s) {
  RunningStats r;
  if (s.n <= 0) return r;
  r.n_ = s.n;
  r.mean_ = s.mean;
  r.m2_ = s.m2;
  r.min_ = s.min;
  r.max_ = s.max;
  return r;
}

double RunningStats::std() const {
  return n_ > 0 ? std::sqrt(std::max(0.0, m2_ / static_cast<double>(n_))) : 0.0;
}

TimingStats::TimingStats(std::vector<StageInfo> stages) : info_(std::move(stages)) {
  reset();
}

void TimingStats::reset() {
  stages_.clear();
  counts_.clear();
  total_.reset();
  for (const StageInfo& s : info_) stages_.push_back({s.id, {}});
}

// The "other" row stays last, so a stage first seen in a later frame goes before it.
TimingStats::Stage& TimingStats::stageFor(const std::string& id) {
  auto it = std::find_if(stages_.begin(), stages_.end(), [&](const Stage& s) { return s.id == id; });
  if (it != stages_.end()) return *it;
  auto at = stages_.end();
  if (id != kOtherStageId && !stages_.empty() && stages_.back().id == kOtherStageId) at = std::prev(at);
  return *stages_.insert(at, Stage{id, {}});
}

void TimingStats::setStage(const std::string& id, const RunningStats& ms) {
  stageFor(id).ms = ms;
}

void TimingStats::add(const Result& result) {
  for (const StageTiming& t : result.timing) stageFor(t.id).ms.add(static_cast<double>(t.ns) / 1e6);
  total_.add(static_cast<double>(result.totalNs()) / 1e6);
  addPointCounts(result.stages);
}

void TimingStats::merge(const TimingStats& other) {
  for (const Stage& s : other.stages_) {
    if (s.ms.count() == 0 &&
        std::none_of(stages_.begin(), stages_.end(), [&](const Stage& m) { return m.id == s.id; }))
      continue;  // a declared stage that never ran in the other part adds nothing
    stageFor(s.id).ms.merge(s.ms);
  }
  total_.merge(other.total_);
  for (const Count& c : other.counts_) {
    auto it =
        std::find_if(counts_.begin(), counts_.end(), [&](const Count& m) { return m.stage == c.stage; });
    if (it == counts_.end()) it = counts_.insert(counts_.end(), Count{c.stage, {}});
    it->points.merge(c.points);
  }
}

void TimingStats::addPointCounts(const std::vector<StageOutput>& stages) {
  for (const StageOutput& s : stages) {
    auto it = std::find_if(counts_.begin(), counts_.end(), [&](const Count& c) { return c.stage == s.id; });
    if (it == counts_.end()) it = counts_.insert(counts_.end(), Count{s.id, {}});
    it->points.add(static_cast<double>(s.pointCount));
  }
}

std::string TimingStats::labelOf(const std::string& id) const {
  if (id == kOtherStageId) return kOtherStageLabel;
  for (const StageInfo& s : info_)
    if (s.id == id) return s.label;
  return id;
}

void TimingStats::writeTimingJson(JsonWriter& w) const {
  w.beginObject();
  w.key("stages").beginArray();
  for (const Stage& s : stages_) {
    if (s.ms.count() == 0) continue;
    w.beginObject().field("id", s.id).field("label", labelOf(s.id));
    w.field("min_ms", s.ms.min())
        .field("max_ms", s.ms.max())
        .field("mean_ms", s.ms.mean())
        .field("std_ms", s.ms.std());
    w.endObject();
  }
  w.endArray();
  w.key("total").beginObject();
  w.field("min_ms", total_.min())
      .field("max_ms", total_.max())
      .field("mean_ms", total_.mean())
      .field("std_ms", total_.std());
  w.endObject();
  w.endObject();
}

void TimingStats::writePointCountsJson(JsonWriter& w) const {
  w.beginArray();
  for (const Count& c : counts_) {
    w.beginObject().field("stage", c.stage);
    w.field("min", c.points.min())
        .field("max", c.points.max())
        .field("mean", c.points.mean())
        .field("std", c.points.std());
    w.endObject();
  }
  w.endArray();
}

}  // namespace lb
