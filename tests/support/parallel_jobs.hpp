// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helper: independent test cases of serial code run on every core.
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace hovcov::test {

/// Runs job(0) .. job(count - 1) on up to hardware_concurrency threads (each job on one thread;
/// jobs must write only their own results). For tests whose independent cases are serial code
/// (the reference integrator, order-2 runs of 50 agents): it makes them use every core.
inline void run_jobs_in_parallel(int count, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int j = next++; j < count; j = next++) job(j);
  };
  const int threads = std::max(1, std::min<int>(count, static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace hovcov::test
