// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: work arrays kept on a thread from one use to the next. A small build (tens of
// sites, as in a simulation step) spends a good share of its time allocating and freeing the
// same per-level arrays; a lease hands out the thread's last set of arrays instead, with their
// capacity, and takes it back at the end of its scope.
// In: nothing (T is default-constructed the first time). Out: a T whose contents are left over
// from an earlier lease, so every user resets what it reads (clear/assign), which keeps results
// independent of the leases' history.
// Nested leases on one thread (oneTBB may run another build's task on a thread waiting in a
// parallel loop) each get their own T: the pool is a free list, never shared while leased.
#include <memory>
#include <utility>
#include <vector>

namespace hovcov::detail {

template <class T>
class Lease {
 public:
  Lease() {
    auto& pool = free_list();
    if (pool.empty()) {
      item_ = std::make_unique<T>();
    } else {
      item_ = std::move(pool.back());
      pool.pop_back();
    }
  }
  ~Lease() {
    if (keep_) free_list().push_back(std::move(item_));
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;

  T& operator*() { return *item_; }
  T* operator->() { return item_.get(); }
  // Frees the arrays at the end of the lease instead of keeping them (a large build's arrays
  // would otherwise stay allocated for the thread's lifetime).
  void discard() { keep_ = false; }

 private:
  static std::vector<std::unique_ptr<T>>& free_list() {
    thread_local std::vector<std::unique_ptr<T>> pool;
    return pool;
  }
  std::unique_ptr<T> item_;
  bool keep_ = true;
};

// Sizes beyond which a lease's arrays are freed rather than kept (about a megabyte).
inline constexpr int kKeptScratchItems = 1 << 14;

// v cleared and resized to n value-initialised items (the same contents as a fresh vector(n)),
// keeping its capacity.
template <class V>
void reset(V& v, std::size_t n) {
  v.clear();
  v.resize(n);
}

}  // namespace hovcov::detail
