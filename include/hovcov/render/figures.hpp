// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The paper's figures (Fig. 4): a partition, the agents' trajectories, the cost over time,
/// and the field view of a cost. Each is built once as a Scene (hovcov/render/scene.hpp), in the
/// conventions of a matplotlib figure: axes with ticks in Q's units (on by default), the
/// canvas's aspect ratio from Q's bounding box, a density or field as a heat map under the cell
/// outlines with a colour bar, obstacles filled, optional agent numbers and a title line; the
/// `*_scene` functions return the scene for any back end (hovcov/render/backends.hpp), the
/// `render_*` functions its PNG pixels.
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
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hovcov/density/density.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/render/backends.hpp"
#include "hovcov/render/colour_map.hpp"
#include "hovcov/render/image.hpp"
#include "hovcov/render/scene.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::render {

/// Which parts of a figure are drawn (YAML `output.figure.layers`).
struct FigureLayers {
  bool cells = true;       ///< cell fills (without a heat map) and outlines
  bool agents = true;      ///< agent dots
  bool heat_map = true;    ///< the density (or field) heat map, when there is one
  bool colour_bar = true;  ///< beside a heat map
  bool axes = true;        ///< box, ticks and tick labels in Q's units
  bool numbers = false;    ///< each agent's index beside its dot
  bool title = true;       ///< the title line (t and H) when the picture has one
  bool obstacles = true;   ///< obstacles filled
};

/// Size, colours and lengths of a picture. Lengths are in pixels of a 1024-pixel picture and
/// scale with max(width, height) / 1024 (width / 1024 when the height follows the aspect).
struct FigureStyle {
  int width = 1024;   ///< picture width in pixels, 1..16384
  /// Picture height in pixels, 1..16384; 0: from the aspect ratio of Q's bounding box (region
  /// pictures; capped at 16384) or 3/4 of the width (the cost plot), as matplotlib's default.
  int height = 0;
  double dpi = 100.0;  ///< scene units per inch in SVG and PDF (the page is width/dpi inches)
  FigureLayers layers;                     ///< what is drawn
  ColourMap colour_map = ColourMap::viridis;  ///< heat maps and colour bars
  Rgb obstacle_colour{128, 128, 128};      ///< obstacle fills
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
  /// Space around the region, as a fraction of min(width, height), when there are no axes.
  double margin = 0.04;
  /// Opacity of the cell fills when a density is shaded underneath.
  double density_cell_opacity = 0.55;
  /// TrueType font file; empty: the font found at configure time (DejaVu Sans).
  std::string font_path;
};

/// The map from the plane to pixel coordinates of a region picture: the region's bounding box
/// (padded by 3% of its larger side when there are axes), scaled uniformly to fit the plot
/// rectangle (the picture less the axes' labels, the title line and the colour bar, or less
/// `margin` without axes) and centred; y grows upwards in the plane and downwards in the image.
struct WorldFrame {
  double scale = 1.0;        ///< pixels per unit
  Vec2 origin = Vec2::Zero();  ///< pixel position of the plane's point (0, 0)
  /// Continuous pixel coordinates of q; pixel (floor(x), floor(y)) contains it.
  Vec2 to_pixel(const Vec2& q) const { return {origin.x() + scale * q.x(), origin.y() - scale * q.y()}; }
};
/// Where a region picture puts things.
struct RegionLayout {
  int width = 0, height = 0;  ///< the picture's size (height resolved from the aspect if 0)
  WorldFrame frame;           ///< plane to pixels
  double left = 0, top = 0, right = 0, bottom = 0;  ///< the axes' box (the padded bounding box), pixels
  std::vector<double> x_ticks, y_ticks;             ///< tick values, Q's units
};
/// @param region      the region drawn.
/// @param style       size, layers, margin and font of the picture.
/// @param colour_bar  whether the picture has a colour bar (room is made on the right).
/// @param title       whether the picture has a title line (room is made at the top).
/// @return the layout used by the region pictures for these arguments.
/// @throws InvalidInput  for a style whose size, supersampling or margin is out of range, or a
///                       picture too small for its labels.  @throws std::runtime_error  no font.
RegionLayout region_layout(const ConvexPolygon& region, const FigureStyle& style = {}, bool colour_bar = false,
                           bool title = false);
/// region_layout(region, style, colour_bar, title).frame.
WorldFrame world_frame(const ConvexPolygon& region, const FigureStyle& style = {}, bool colour_bar = false,
                       bool title = false);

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
/// number of agents; in a run where agents leave or arrive (events), every agent id of the run,
/// one not yet arrived held at its arrival point and one gone held where it left, and `present`
/// says who takes part in each step.
struct Trajectories {
  std::vector<double> times;      ///< one time per step (not drawn; for the caller's bookkeeping)
  std::vector<Points> positions;  ///< positions[s][i]: agent i at step s, plane coordinates
  /// present[s]: the agents (indices into positions[s], ascending) present at step s; empty:
  /// every agent at every step.
  std::vector<std::vector<int>> present;
};

/// The positions of the agents present at step s (all of positions[s] when `present` is empty).
/// @throws InvalidInput  s out of range; present[s] not ascending or out of range.
Points present_positions(const Trajectories& trajectories, std::size_t s);

/// Values of a scalar field on a grid over the rectangle [lo, hi]: values[j * nx + i] at the
/// centre of grid cell (i, j), i to the right, j upwards (row 0 at the bottom, lo.y()).
struct ScalarField {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Ones();  ///< the rectangle, lo < hi
  int nx = 0, ny = 0;                          ///< grid cells per side, >= 1
  std::vector<double> values;                  ///< nx * ny values (NaN: not drawn, lowest colour)
  std::string label;                           ///< the colour bar's label (UTF-8)
  bool log_scale = false;                      ///< colour by log10 (values <= 0 take the lowest colour)
  /// A fixed colour scale [lo, hi] (e.g. one for all of an animation's frames); none: the
  /// values' own range.
  std::optional<std::array<double, 2>> range;
};
/// @param region  its bounding box is the field's rectangle.
/// @param n       grid cells along the longer side (the other side in proportion, >= 1).
/// @param f       the field, called at every grid cell centre (in order, row by row).
/// @param label   for the colour bar.
/// @return the sampled field.
ScalarField sample_field(const ConvexPolygon& region, int n, const std::function<double(const Vec2&)>& f,
                         std::string label);

/// Options of the partition picture.
struct PartitionPicture {
  /// A heat map of phi under the cell outlines (cells then not filled), with a colour bar;
  /// nullptr: none.
  const Density* density = nullptr;
  /// Instead of the density: a field view, e.g. a cost's f(q) (sample_cost_field); nullptr: none.
  const ScalarField* field = nullptr;
  /// Draws these paths (trajectory colour) under the agents, e.g. for animation frames.
  const Trajectories* trail = nullptr;
  /// Obstacles, plane coordinates: each a polygon (either orientation), filled with the style's
  /// obstacle colour over the cells and outlined.
  std::vector<Points> obstacles;
  /// The title line above the plot (e.g. title_line(t, H)); empty: none.
  std::string title;
};
/// "t = 12.5    H = 0.0123" (t with up to 4 significant digits, H with 6).
std::string title_line(double t, double H);

/// Fig. 4 (a)/(c) as a scene: cells filled by `cell_colouring` (or outlined over a heat map),
/// cell edges, obstacles, the region's outline, the agents as dots, axes, colour bar, title.
/// @param diagram  the partition; its sites are the agents.
/// @param style    size, colours, lengths and layers.
/// @param picture  optional heat map, trail, obstacles and title.
/// @return the scene, region_layout(...).width x height.
/// @throws InvalidInput  for a style out of range, a trail with no steps or steps of differing
///                       agent counts, or a field whose size does not match.
/// @throws std::runtime_error  if the font cannot be loaded.
Scene partition_scene(const OrderKDiagram& diagram, const FigureStyle& style = {},
                      const PartitionPicture& picture = {});
/// draw_png(partition_scene(diagram, style, picture), style.supersample).
Image render_partition(const OrderKDiagram& diagram, const FigureStyle& style = {},
                       const PartitionPicture& picture = {});

/// Fig. 4 (b): the region's outline, one curve per agent through its positions, the start
/// positions as dots and the final positions as circles.
/// @param region        the region, whose outline is drawn and which sets the frame.
/// @param trajectories  the paths, at least one step.
/// @param style         size, colours and lengths.
/// @param domain        Q when it is not convex (region is then its hull): its outer ring is
///                      drawn and its holes filled; null: region's outline.
/// @throws InvalidInput  for no steps, steps of differing agent counts, or a style out of range.
/// @throws std::runtime_error  if the font cannot be loaded.
Scene trajectories_scene(const ConvexPolygon& region, const Trajectories& trajectories,
                         const FigureStyle& style = {}, const Region* domain = nullptr);
/// draw_png(trajectories_scene(region, trajectories, style), style.supersample).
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
/// @return the scene (style.width x the style's height, 3/4 of the width if 0).
/// @throws InvalidInput  as cost_plot_layout.
/// @throws std::runtime_error  if the label font cannot be loaded.
Scene cost_scene(const CostSeries& cost, const CostPlotOptions& options = {}, const FigureStyle& style = {});
/// draw_png(cost_scene(cost, options, style), style.supersample).
Image render_cost(const CostSeries& cost, const CostPlotOptions& options = {},
                  const FigureStyle& style = {});

/// What a run hands over for its pictures.
struct RunFigures {
  const OrderKDiagram* initial = nullptr;   ///< partition at t = 0
  const OrderKDiagram* final = nullptr;     ///< partition at the last step
  Trajectories trajectories;                ///< the agents' paths over the run
  CostSeries cost;                          ///< the cost over the run
  const Density* density = nullptr;         ///< heat map under the partitions if not nullptr
  /// A density that moves: phi at the last step for the final partition (`density` is then
  /// phi at t = 0, for the initial one); nullptr: `density` for both.
  const Density* density_final = nullptr;
  const ScalarField* field_initial = nullptr;  ///< instead: the field view at t = 0 (and titles' H)
  const ScalarField* field_final = nullptr;    ///< and at the last step
  std::vector<Points> obstacles;            ///< filled in the region pictures
  std::vector<FigureFormat> formats{FigureFormat::png};  ///< each figure in each format
};

/// Writes `dir`/partition_initial.EXT, trajectories.EXT, partition_final.EXT, cost.EXT for each
/// EXT of `figures.formats` (docs/output-formats.md), each whole or not at all; the partitions
/// titled with t and H.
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
