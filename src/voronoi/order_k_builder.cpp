// SPDX-License-Identifier: GPL-3.0-or-later
#include <optional>

#include "diagram_build.hpp"
#include "k_set_construction.hpp"

namespace hovcov {

// What one build hands to the next.
struct OrderKBuilder::State {
  detail::BuildStructure structure;  // the last build's triangulations
  bool has_structure = false;
  std::optional<OrderKDiagram> spare;  // a recycled diagram, whose storage the next build takes
  OrderKBuildStats stats;
};

OrderKBuilder::OrderKBuilder(const OrderKOptions& options) : options_(options), state_(std::make_unique<State>()) {
  detail::validate_build({Vec2(0, 0), Vec2(1, 0)}, 1, options);
}
OrderKBuilder::~OrderKBuilder() = default;
OrderKBuilder::OrderKBuilder(OrderKBuilder&&) noexcept = default;
OrderKBuilder& OrderKBuilder::operator=(OrderKBuilder&&) noexcept = default;

OrderKDiagram OrderKBuilder::build(Points sites, ConvexPolygon region, int order) {
  if (!state_) state_ = std::make_unique<State>();  // moved from: start afresh
  detail::validate_build(sites, order, options_);
  return build_into(OrderKDiagram(std::move(sites), std::move(region), order, OrderKDiagram::Unbuilt{}));
}

OrderKDiagram OrderKBuilder::build(Points sites, const Region& region, int order) {
  if (!state_) state_ = std::make_unique<State>();  // moved from: start afresh
  detail::validate_build(sites, order, options_);
  return build_into(OrderKDiagram(std::move(sites), region, order, OrderKDiagram::Unbuilt{}));
}

OrderKDiagram OrderKBuilder::build_into(OrderKDiagram diagram) {
  const int order = diagram.order_;
  // A recycled diagram's lists go to the construction (cells' T and polygons, adjacency) and to
  // the new diagram (cells, cells_of, N_i), so that their capacity is reused.
  detail::KSetResult storage;
  const bool recycled = state_->spare.has_value();
  if (recycled) {
    OrderKDiagram& old = *state_->spare;
    storage.cells.resize(old.cells_.size());
    for (std::size_t c = 0; c < storage.cells.size(); ++c) {
      storage.cells[c].sites = std::move(old.cells_[c].sites);
      storage.cells[c].polygon = std::move(old.cells_[c].polygon);
      old.cells_[c].pieces.clear();
      old.cells_[c].triangles.clear();
    }
    storage.adjacency = std::move(old.adjacency_);
    diagram.cells_ = std::move(old.cells_);
    diagram.cells_of_ = std::move(old.cells_of_);
    diagram.neighbors_ = std::move(old.neighbors_);
    state_->spare.reset();
  }
  const detail::BuildSettings settings = detail::settings_of(options_);
  detail::BuildStructure next;
  const detail::BuildReuse reuse{state_->has_structure ? &state_->structure : nullptr, &next,
                                 recycled ? &storage : nullptr};
  detail::in_arena(options_.threads, [&] {
    detail::KSetResult raw = detail::build_order_k(diagram.sites_, diagram.region_.vertices(), order, settings, reuse);
    state_->stats = std::move(raw.stats);
    diagram.finish(std::move(raw), settings.parallel);
  });
  state_->structure = std::move(next);
  state_->has_structure = true;
  return diagram;
}

void OrderKBuilder::recycle(OrderKDiagram&& spent) {
  if (!state_) state_ = std::make_unique<State>();
  state_->spare.emplace(std::move(spent));
}

const OrderKBuildStats& OrderKBuilder::last_stats() const {
  static const OrderKBuildStats none;
  return state_ ? state_->stats : none;
}

void OrderKBuilder::clear() { state_ = std::make_unique<State>(); }

}  // namespace hovcov
