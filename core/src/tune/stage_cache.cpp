#include "lidarbench/tune/stage_cache.h"

#include <deque>
#include <future>
#include <map>

#include "lidarbench/error.h"

#ifdef LB_HAVE_TBB
#include <tbb/task_arena.h>
#endif

namespace lb {

struct StageCache::Impl {
  struct Entry {
    std::type_index type = std::type_index(typeid(void));
    std::shared_future<std::shared_ptr<const void>> value;
    std::vector<StageTiming> timings;  // what computing it recorded (valid once value is ready)
  };
  std::map<std::string, std::vector<std::string>> reads;  // stage id -> keys (declared stages only)
  mutable std::mutex mutex;
  std::map<std::string, std::shared_ptr<Entry>> entries;
  std::deque<std::string> order;  // insertion order, for the bound
  size_t maxEntries = 0;
  int64_t hits = 0, misses = 0;
};

StageCache::StageCache(const PluginInfo& plugin, size_t maxEntries) : d_(std::make_unique<Impl>()) {
  d_->maxEntries = maxEntries;
  for (const StageInfo& s : plugin.stages)
    if (s.declaresReads) d_->reads[s.id] = s.reads;
}

StageCache::~StageCache() = default;

std::string StageCache::keyOf(const std::vector<std::string>& stageIds, const ParameterValues& values) const {
  std::string key;
  for (const std::string& id : stageIds) {
    const auto it = d_->reads.find(id);
    if (it == d_->reads.end()) return {};
    key += id + "{";
    for (const std::string& k : it->second) {
      if (!values.contains(k)) return {};
      key += k + "=" + valueToString(values.get(k)) + ";";
    }
    key += "}";
  }
  return key;
}

namespace {
// Timings recorded between two snapshots of a context (ids that appeared or grew).
std::vector<StageTiming> timingDelta(const std::vector<StageTiming>& before,
                                     const std::vector<StageTiming>& after) {
  std::vector<StageTiming> delta;
  for (const StageTiming& t : after) {
    int64_t earlier = 0;
    for (const StageTiming& b : before)
      if (b.id == t.id) earlier = b.ns;
    if (t.ns != earlier) delta.push_back({t.id, t.ns - earlier});
  }
  return delta;
}
}  // namespace

std::shared_ptr<const void> StageCache::reuseErased(
    RunContext& ctx, const std::string& key, std::type_index type,
    const std::function<std::shared_ptr<const void>()>& compute) {
  if (key.empty() || ctx.frameSlot() < 0) return compute();
  const std::string full = std::to_string(ctx.frameSlot()) + "|" + key;
  std::shared_ptr<Impl::Entry> entry;
  std::promise<std::shared_ptr<const void>> promise;
  bool owner = false;
  {
    std::lock_guard lock(d_->mutex);
    auto& slot = d_->entries[full];
    if (!slot) {
      slot = std::make_shared<Impl::Entry>();
      slot->type = type;
      slot->value = promise.get_future().share();
      owner = true;
      ++d_->misses;
      d_->order.push_back(full);
      // Users of a dropped entry keep it alive through their shared_ptr.
      while (d_->maxEntries && d_->order.size() > d_->maxEntries) {
        d_->entries.erase(d_->order.front());
        d_->order.pop_front();
      }
    } else {
      ++d_->hits;
    }
    entry = slot;
  }
  if (entry->type != type) throw Error("internal: stage cache entry '" + key + "' holds another type");  // i18n-ok: internal
  if (!owner) {
    std::shared_ptr<const void> value = entry->value.get();  // rethrows the owner's exception
    for (const StageTiming& t : entry->timings) ctx.record(t.id, t.ns);
    return value;
  }
  const std::vector<StageTiming> before = ctx.timings();
  try {
    std::shared_ptr<const void> value;
#ifdef LB_HAVE_TBB
    // Waiters block on the future: keep this thread from stealing their tasks while it computes.
    tbb::this_task_arena::isolate([&] { value = compute(); });
#else
    value = compute();
#endif
    entry->timings = timingDelta(before, ctx.timings());
    promise.set_value(value);
    return value;
  } catch (...) {
    {
      std::lock_guard lock(d_->mutex);
      if (auto it = d_->entries.find(full); it != d_->entries.end() && it->second == entry)
        d_->entries.erase(it);
      // a later request computes again (e.g. after a cancelled run)
    }
    promise.set_exception(std::current_exception());
    throw;
  }
}

int64_t StageCache::hits() const {
  std::lock_guard lock(d_->mutex);
  return d_->hits;
}

int64_t StageCache::misses() const {
  std::lock_guard lock(d_->mutex);
  return d_->misses;
}

void StageCache::clear() {
  std::lock_guard lock(d_->mutex);
  d_->entries.clear();
  d_->order.clear();
}

}  // namespace lb
