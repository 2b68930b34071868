#include "mujoco_adapter/model_cache.h"

#include <chrono>
#include <map>
#include <memory>
#include <mutex>

namespace testbed::sim {
namespace {

struct Cache {
  std::mutex mutex;  // guards the map and the statistics, never held while compiling
  std::map<std::string, std::shared_ptr<const mjModel>> models;
  ModelCacheStats stats;
};

Cache& TheCache() {
  static Cache cache;
  return cache;
}

}  // namespace

MjModelPtr CompiledModelCopy(const std::string& key, const std::function<MjModelPtr()>& compile) {
  Cache& cache = TheCache();
  std::shared_ptr<const mjModel> compiled;
  {
    const std::lock_guard<std::mutex> hold(cache.mutex);
    const auto it = cache.models.find(key);
    if (it != cache.models.end()) compiled = it->second;
    ++cache.stats.copies;
  }
  if (!compiled) {
    // Compiled outside the cache's lock (under the compiler's own): two
    // threads asking for a new model at once may both compile it; the first
    // one stored wins and both results are the same model.
    const auto start = std::chrono::steady_clock::now();
    MjModelPtr fresh = compile();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::lock_guard<std::mutex> hold(cache.mutex);
    ++cache.stats.compiles;
    cache.stats.locked_s += seconds;
    compiled =
        cache.models.emplace(key, std::shared_ptr<const mjModel>(fresh.release(), MjModelDeleter()))
            .first->second;
  }
  mjModel* copy = mj_copyModel(nullptr, compiled.get());
  if (copy == nullptr) throw MujocoError("mj_copyModel failed");
  return MjModelPtr(copy);
}

ModelCacheStats ModelCacheStatistics() {
  const std::lock_guard<std::mutex> hold(TheCache().mutex);
  return TheCache().stats;
}

}  // namespace testbed::sim
