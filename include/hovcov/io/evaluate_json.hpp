// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The `evaluate --json` document (docs/output-formats.md). Thread-safety: a pure function.
#include <string>

#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::io {

/// `{"H": h, "agents": [{"position", "gradient", "mass_W", "centroid_W", "neighbors"}, ...]}`,
/// one agent per line in site order; numbers in shortest round-trip form (as partition_json),
/// neighbours N_i ascending.
/// @param[in] diagram     the partition the evaluation was made on (positions, N_i)
/// @param[in] evaluation  coverage::evaluate(diagram, ...)
/// @throws InvalidInput  if the evaluation's per-agent vectors do not have one entry per site, or
///                       a value is NaN or infinite (JSON has no such numbers).
std::string evaluate_json(const OrderKDiagram& diagram, const coverage::Evaluation& evaluation);

}  // namespace hovcov::io
