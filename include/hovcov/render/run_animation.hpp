// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run as an animation: one partition frame (the trail so far, title with t and H) every
/// `every`-th step of the trajectories and at the last, encoded in memory (animation.hpp).
/// Each frame is the partition picture of the diagram in Q itself (a region with holes: the
/// cells cut by Q drawn from their pieces, the holes filled) of the agents present at its step
/// (`Trajectories::present`, for runs with events), with the heat map of phi at the frame's
/// time when the density moves.
/// Thread-safety: as render_partition.
#include <functional>
#include <string>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/render/figures.hpp"

namespace hovcov::render {

/// What the frames show besides the partition.
struct AnimationContent {
  const Density* density = nullptr;  ///< heat map of phi (not for a uniform density)
  /// A density that moves: the heat map of phi(., t) at each frame's time t (instead of
  /// `density`), on one colour scale for all frames (phi's range over the frames' times);
  /// nullptr: none.
  const DensityOverTime* density_over_time = nullptr;
  /// Or a heat map per frame (e.g. the cost's field at the frame's positions); empty: none.
  std::function<ScalarField(const Points& positions)> field;
  std::vector<Points> obstacles;  ///< filled, besides Q's own holes
  bool trail = true;              ///< the paths so far
};

/// Writes the animation `path` (.mp4 or .gif), whole or not at all.
/// @param path          the file.
/// @param region        Q (holes allowed).
/// @param order         k.
/// @param trajectories  the written steps, at least one.
/// @param cost          t and H of the same steps (as many).
/// @param style         the frames' style (width; height 0: from the aspect).
/// @param content       heat map, obstacles, trail.
/// @param fps           frames per second, 1..120.
/// @param every         a frame every N-th step (and the last), >= 1.
/// @return the number of frames.
/// @throws InvalidInput  for mismatched inputs or out-of-range values.
/// @throws io::IoError  the file cannot be written.  @throws std::runtime_error  FFmpeg fails.
int write_run_animation(const std::string& path, const Region& region, int order,
                        const Trajectories& trajectories, const CostSeries& cost, const FigureStyle& style,
                        const AnimationContent& content, int fps, int every);

/// Frame `step` of the animation write_run_animation(..., every) makes, as it draws it: the
/// partition of the step's positions in Q (render_partition), the trail up to the step, the
/// title with its t and H, phi at its t when the density moves (the colour scale: phi's range
/// over all the frames' times, the same for every frame).
/// @throws InvalidInput  for mismatched inputs, every < 1, a step that is not a frame; as
///                       render_partition.
Image run_animation_frame(const Region& region, int order, const Trajectories& trajectories, const CostSeries& cost,
                          const FigureStyle& style, const AnimationContent& content, std::size_t step,
                          int every = 1);

/// The field view of a cost: f(d_1..d_k) at each grid cell centre of Q's bounding box, the d_t
/// the distances to the k nearest agents (Lemma 1: the cell's agents); `negate` shows -f (the
/// bistatic radar's f = -P_D then shows P_D).
/// @param region  Q.
/// @param sites   the agents, at least k.
/// @param k       the order.
/// @param cost    f.
/// @param n       grid cells along the longer side.
/// @param negate  show -f.
/// @param label   the colour bar's label.
ScalarField sample_cost_field(const ConvexPolygon& region, const Points& sites, int k, const CostFunction& cost, int n,
                              bool negate, std::string label);

}  // namespace hovcov::render
