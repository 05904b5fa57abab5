#pragma once
// A minimal fork-join loop for the roadmap's embarrassingly parallel phases. Results must be
// written to per-index slots so the outcome does not depend on scheduling.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace attache::motion {

/// Number of worker threads to use for `requested` (0 = all hardware threads).
inline unsigned worker_count(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls body(i, worker) for i in [0, n) on `workers` threads (the caller is worker 0). Indices
/// are handed out dynamically; `stop()` is polled before each index and ends the loop early.
/// body must not throw.
inline void parallel_for(std::size_t n, unsigned workers,
                         const std::function<void(std::size_t i, unsigned worker)>& body,
                         const std::function<bool()>& stop = {}) {
  std::atomic<std::size_t> next{0};
  const auto run = [&](unsigned worker) {
    for (;;) {
      if (stop && stop()) return;
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      body(i, worker);
    }
  };
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, std::max<std::size_t>(n, 1)));
  std::vector<std::thread> threads;
  threads.reserve(workers > 0 ? workers - 1 : 0);
  for (unsigned w = 1; w < workers; ++w) threads.emplace_back(run, w);
  run(0);
  for (auto& t : threads) t.join();
}

}  // namespace attache::motion
