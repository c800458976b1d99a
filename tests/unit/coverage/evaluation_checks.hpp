// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Comparisons of coverage::evaluate's results shared by the coverage tests: two evaluations
// of one diagram (expect_same), and an evaluation against the independent quadtree reference
// (reference_errors).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {

/// H, the gradient, C_W and M_W of `a` within `tol` of `b` (H and the gradient relative);
/// with `cells`, each cell's H too (relative to |H|).
inline void expect_same(const coverage::Evaluation& a, const coverage::Evaluation& b, double tol,
                        bool cells = false) {
  EXPECT_NEAR(a.H, b.H, tol * std::abs(b.H));
  EXPECT_LT(max_abs_diff(a.gradient, b.gradient), tol * max_abs(b.gradient));
  EXPECT_LT(max_abs_diff(a.centroid_W, b.centroid_W), tol);
  for (std::size_t i = 0; i < a.mass_W.size(); ++i) EXPECT_NEAR(a.mass_W[i], b.mass_W[i], tol);
  for (std::size_t c = 0; cells && c < a.cell_H.size(); ++c)
    EXPECT_NEAR(a.cell_H[c], b.cell_H[c], tol * std::abs(b.H));
}

/// Relative errors of an evaluation against the reference: H, the largest M_W error over the
/// largest M_W, the largest gradient error over the largest gradient entry.
struct ReferenceErrors {
  double H = 0, mass_W = 0, gradient = 0;
};
inline ReferenceErrors reference_errors(const coverage::Evaluation& ev, const Reference& ref) {
  double m_err = 0, m_scale = 0;
  for (std::size_t i = 0; i < ref.mass_W.size(); ++i) {
    m_err = std::max(m_err, std::abs(ev.mass_W[i] - ref.mass_W[i]));
    m_scale = std::max(m_scale, ref.mass_W[i]);
  }
  return {std::abs(ev.H - ref.H) / std::abs(ref.H), m_err / m_scale,
          max_abs_diff(ev.gradient, ref.gradient) / max_abs(ref.gradient)};
}

}  // namespace hovcov::test
