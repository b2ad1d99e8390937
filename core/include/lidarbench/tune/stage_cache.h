#pragma once
// Reuse of a stage's output between the combinations of a sweep. A plugin declares in metadata.json which
// parameter keys each stage reads ("stages": [{"id": "ca", "label": "…", "reads": ["crop_distance", …]}]);
// when a combination leaves those keys unchanged for the same frame, the plugin can take the earlier
// combination's output instead of computing it again. Outside a sweep RunContext::stageCache() is null
// and plugins compute as usual. Thread-safe; the cached values are shared read-only.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "lidarbench/plugin/algorithm.h"
#include "lidarbench/plugin/run_context.h"

namespace lb {

class StageCache {
 public:
  // `maxEntries` > 0 bounds the memory: beyond it the oldest entries are dropped (computed again if asked).
  explicit StageCache(const PluginInfo& plugin, size_t maxEntries = 0);
  ~StageCache();

  // The cache key of `stageIds` (a stage and the earlier ones it depends on) for `values`: the values of
  // every key those stages declare. Empty when one of them declares no "reads" (no reuse).
  std::string keyOf(const std::vector<std::string>& stageIds, const ParameterValues& values) const;

  // The output of a stage for (ctx's frame slot, key): computed by `compute` the first time (other
  // threads asking for the same entry wait), shared afterwards. Stage timings that `compute` records on
  // `ctx` are stored with it and recorded again on every reuse, so timing statistics show the cost of
  // the combination as if it had run alone. Without a key (empty) it just computes.
  template <class T>
  std::shared_ptr<const T> reuse(RunContext& ctx, const std::string& key, const std::function<T()>& compute) {
    auto erased = reuseErased(
        ctx, key, std::type_index(typeid(T)),
        [&compute]() -> std::shared_ptr<const void> { return std::make_shared<const T>(compute()); });
    return std::static_pointer_cast<const T>(erased);
  }

  int64_t hits() const;
  int64_t misses() const;
  void clear();

 private:
  std::shared_ptr<const void> reuseErased(RunContext& ctx, const std::string& key, std::type_index type,
                                          const std::function<std::shared_ptr<const void>()>& compute);
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace lb
