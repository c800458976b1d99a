// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The paper's figures (Fig. 4): a partition, the agents' trajectories, the cost over time.
///
/// Each picture is drawn off screen with OSMesa (no display, window system or GPU) at
/// `supersample` times the requested size and box-filtered down, which antialiases fills, lines
/// and dots alike; the opaque partition (cells, outline, the outside of the region) and all
/// dots and rings are painted into the same canvas after OpenGL, as exact row spans
/// (src/render/gl_canvas.hpp says why), so that an opaque partition picture, which then has
/// nothing for OpenGL, does not use it at all; text is FreeType, composited on the final image. Everything is drawn in a fixed order (cells
/// in cell order, then edges, then agents), so the same input gives the same pixels and, through
/// `encode_png`, the same bytes, whatever the machine's thread count (see
/// src/render/gl_canvas.cpp for the OSMesa driver settings).
///
/// Lengths and positions in the pictures are in pixels (x to the right, y down); the plane's
/// coordinates are those of the diagram (y up).
///
/// Thread-safety: every function may be called from any thread at the same time; the OpenGL
/// work is serialised on one process-wide OSMesa context, created lazily by the first picture
/// and kept for the life of the process. The inputs are only read.
///
/// Errors: InvalidInput (hovcov/error.hpp) for bad arguments, io::IoError for files that cannot
/// be written, std::runtime_error if OSMesa cannot give a context or the label font cannot be
/// loaded.
#include <string>
#include <vector>

#include "hovcov/density/density.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/render/image.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::render {

/// Size, colours and lengths of a picture. Lengths are in pixels of a 1024-pixel picture and
/// scale with min(width, height) / 1024.
struct FigureStyle {
  int width = 1024;   ///< picture width in pixels, 1..16384
  int height = 1024;  ///< picture height in pixels, 1..16384
  /// Canvas oversampling per axis (1..8); lowered automatically so that the canvas side stays
  /// within 16384.
  int supersample = 2;
  Rgb background{255, 255, 255};      ///< outside the region, behind the trajectories and plot
  Rgb edge_colour{55, 55, 60};        ///< cell edges
  Rgb outline_colour{0, 0, 0};        ///< the region's boundary
  Rgb agent_colour{0, 0, 0};          ///< agent dots, trajectory start points
  Rgb trajectory_colour{30, 90, 210}; ///< the paper's blue curves
  Rgb final_colour{220, 30, 30};      ///< the paper's red circles at the final positions
  Rgb curve_colour{30, 90, 210};      ///< the cost curve
  Rgb axis_colour{0, 0, 0};           ///< axes, ticks and labels
  double edge_width = 2.5;            ///< cell edges, centred on the cell boundaries
  double outline_width = 3.5;         ///< the region's boundary, centred on it
  double agent_radius = 6.0;          ///< agent dots in partition pictures
  double start_radius = 4.0;          ///< start dots in the trajectory picture
  double trajectory_width = 2.0;      ///< trajectory curves (and trails)
  double final_radius = 9.0;          ///< radius of the final-position circles (ring centre line)
  double final_ring_width = 2.5;      ///< their line width
  double curve_width = 3.0;           ///< the cost curve
  double axis_width = 2.0;            ///< the plot's box and ticks
  double font_size = 28.0;            ///< tick labels; axis labels are 1.25 times this
  /// Space around the region, as a fraction of min(width, height).
  double margin = 0.04;
  /// Opacity of the cell fills when a density is shaded underneath.
  double density_cell_opacity = 0.55;
  /// TrueType font file; empty: the font found at configure time (DejaVu Sans).
  std::string font_path;
};

/// The map from the plane to pixel coordinates of a region picture: the region's bounding box,
/// with `margin` around it, scaled uniformly to fit and centred; y grows upwards in the plane and
/// downwards in the image.
struct WorldFrame {
  double scale = 1.0;        ///< pixels per unit
  Vec2 origin = Vec2::Zero();  ///< pixel position of the plane's point (0, 0)
  /// Continuous pixel coordinates of q; pixel (floor(x), floor(y)) contains it.
  Vec2 to_pixel(const Vec2& q) const { return {origin.x() + scale * q.x(), origin.y() - scale * q.y()}; }
};
/// @param region  the region drawn; its bounding box fills the picture less the margin.
/// @param style   size and margin of the picture.
/// @return the map used by render_partition and render_trajectories for this region and style.
/// @throws InvalidInput  for a style whose size, supersampling or margin is out of range.
WorldFrame world_frame(const ConvexPolygon& region, const FigureStyle& style = {});

/// Greedy graph colouring of the cells over `adjacency()`, in cell order: cell c gets the
/// smallest colour index not taken by an adjacent cell of lower index. Deterministic; adjacent
/// cells differ.
/// @param diagram  any diagram.
/// @return one colour index >= 0 per cell of `diagram.cells()`, in the same order.
std::vector<int> cell_colouring(const OrderKDiagram& diagram);
/// The fill of colour index i: twelve pastel colours, then further pastel hues.
/// @param index  a colour index (as from cell_colouring), >= 0.
/// @return the colour; the same index always gives the same colour.
Rgb pastel_colour(int index);

/// Agents' positions over time: positions[s][i] is agent i at times[s]. Every step has the same
/// number of agents.
struct Trajectories {
  std::vector<double> times;      ///< one time per step (not drawn; for the caller's bookkeeping)
  std::vector<Points> positions;  ///< positions[s][i]: agent i at step s, plane coordinates
};

/// Options of the partition picture.
struct PartitionPicture {
  /// Shades phi under the (then translucent) cells, darker where phi is larger; nullptr: none.
  const Density* density = nullptr;
  /// Draws these paths (trajectory colour) under the agents, e.g. for animation frames.
  const Trajectories* trail = nullptr;
};

/// Fig. 4 (a)/(c): cells filled by `cell_colouring`, cell edges, the region's outline, the agents
/// as dots.
/// @param diagram  the partition; its sites are the agents.
/// @param style    size, colours and lengths.
/// @param picture  optional density shading and trail.
/// @return the style.width x style.height picture.
/// @throws InvalidInput  for a style out of range, or a trail with no steps or steps of
///                       differing agent counts.
/// @throws std::runtime_error  if OSMesa cannot give a context.
Image render_partition(const OrderKDiagram& diagram, const FigureStyle& style = {},
                       const PartitionPicture& picture = {});

/// Fig. 4 (b): the region's outline, one curve per agent through its positions, the start
/// positions as dots and the final positions as circles.
/// @param region        the region, whose outline is drawn and which sets the frame.
/// @param trajectories  the paths, at least one step.
/// @param style         size, colours and lengths.
/// @return the style.width x style.height picture.
/// @throws InvalidInput  for no steps, steps of differing agent counts, or a style out of range.
/// @throws std::runtime_error  if OSMesa cannot give a context.
Image render_trajectories(const ConvexPolygon& region, const Trajectories& trajectories,
                          const FigureStyle& style = {});

/// The cost over time: H[s] at t[s], t increasing.
struct CostSeries {
  std::vector<double> t;  ///< sample times, non-decreasing
  std::vector<double> H;  ///< the cost at each time, as many as t
};
/// Axis choices of the cost plot.
struct CostPlotOptions {
  bool log_scale = false;  ///< logarithmic H axis (every H must then be > 0)
  std::string x_label = "t";  ///< label under the time axis (UTF-8)
  std::string y_label = "H";  ///< label left of the cost axis (UTF-8)
};

/// Where the cost plot puts things: the plot rectangle in pixels and its data ranges.
struct CostPlotLayout {
  double left = 0;    ///< plot rectangle's left side, pixel column
  double right = 0;   ///< its right side
  double top = 0;     ///< its top, pixel row
  double bottom = 0;  ///< its bottom
  double t_min = 0;   ///< the time at the left side
  double t_max = 1;   ///< the time at the right side
  double h_min = 0;   ///< H (log10 H when log_scale) at the bottom
  double h_max = 1;   ///< H (log10 H when log_scale) at the top
  bool log_scale = false;        ///< whether the H axis is logarithmic
  std::vector<double> t_ticks;   ///< time tick values
  std::vector<double> h_ticks;   ///< H tick values (exponents of 10 when log_scale)
  /// @param t  a time.
  /// @param H  a cost (> 0 when log_scale).
  /// @return continuous pixel coordinates of the point (t, H).
  Vec2 to_pixel(double t, double H) const;
};
/// Where render_cost puts the plot, its ranges and ticks, for the same arguments.
/// @param cost     the samples.
/// @param options  axis choices.
/// @param style    size and lengths (the labels' sizes set the margins).
/// @return the layout.
/// @throws InvalidInput  for fewer than one sample, sizes that differ, non-finite values,
///                       decreasing t, H <= 0 with log_scale, a style out of range, or a picture
///                       too small for its labels.
/// @throws std::runtime_error  if the label font cannot be loaded.
CostPlotLayout cost_plot_layout(const CostSeries& cost, const CostPlotOptions& options = {},
                                const FigureStyle& style = {});

/// Fig. 4 (d): H against t, with a box, ticks and tick labels, axis labels.
/// @param cost     the samples.
/// @param options  axis choices.
/// @param style    size, colours, lengths and font.
/// @return the style.width x style.height picture.
/// @throws InvalidInput  as cost_plot_layout.
/// @throws std::runtime_error  if the label font cannot be loaded or OSMesa cannot give a context.
Image render_cost(const CostSeries& cost, const CostPlotOptions& options = {},
                  const FigureStyle& style = {});

/// What a run hands over for its pictures.
struct RunFigures {
  const OrderKDiagram* initial = nullptr;   ///< partition at t = 0
  const OrderKDiagram* final = nullptr;     ///< partition at the last step
  Trajectories trajectories;                ///< the agents' paths over the run
  CostSeries cost;                          ///< the cost over the run
  const Density* density = nullptr;         ///< shaded under the partitions if not nullptr
};

/// Writes `dir`/partition_initial.png, trajectories.png, partition_final.png, cost.png
/// (docs/output-formats.md), each whole or not at all.
/// @param dir           an existing directory.
/// @param figures       the partitions (both set), trajectories, cost and optional density.
/// @param style         for all four pictures.
/// @param cost_options  for cost.png.
/// @throws io::IoError  a file cannot be written.
/// @throws InvalidInput  a partition is missing, or as the render_* functions.
/// @throws std::runtime_error  as the render_* functions.
void write_run_figures(const std::string& dir, const RunFigures& figures,
                       const FigureStyle& style = {}, const CostPlotOptions& cost_options = {});

/// "frame_00042.png" for index 42 (five digits at least).
/// @param index  the frame's number, >= 0.
/// @return the file name, without directory.
/// @throws InvalidInput  for a negative index.
std::string frame_file_name(int index);

/// Writes `dir`/frames/frame_NNNNN.png (creating `dir`/frames): the partition of one written
/// step, with the trail so far if `picture.trail` is set.
/// @param dir      the run's output directory.
/// @param index    the frame's number, >= 0.
/// @param diagram  the partition of the step.
/// @param style    as render_partition.
/// @param picture  as render_partition.
/// @throws io::IoError  the folder or the file cannot be written.
/// @throws InvalidInput  for a negative index, or as render_partition.
/// @throws std::runtime_error  as render_partition.
void write_frame(const std::string& dir, int index, const OrderKDiagram& diagram,
                 const FigureStyle& style = {}, const PartitionPicture& picture = {});

}  // namespace hovcov::render
