#pragma once
// For one scope: builds of at least `min_sites` sites are split into two parts of Q
// (src/voronoi/region_split.hpp), optionally at a given coordinate.
#include <optional>

#include "../../src/voronoi/region_split.hpp"

namespace hovcov::test {

// (Scopes nest: each restores what it found.)
struct SplitScope {
  explicit SplitScope(int min_sites, std::optional<double> at = std::nullopt)
      : min_sites_(detail::split_min_sites_override()),
        at_set_(detail::split_at_override_set()),
        at_(detail::split_at_override()) {
    detail::split_min_sites_override() = min_sites;
    detail::split_at_override_set() = at.has_value();
    detail::split_at_override() = at.value_or(0.0);
  }
  ~SplitScope() {
    detail::split_min_sites_override() = min_sites_;
    detail::split_at_override_set() = at_set_;
    detail::split_at_override() = at_;
  }
  SplitScope(const SplitScope&) = delete;
  SplitScope& operator=(const SplitScope&) = delete;

 private:
  int min_sites_;
  bool at_set_;
  double at_;
};

}  // namespace hovcov::test
