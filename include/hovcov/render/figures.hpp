#pragma once
/// @file
/// The paper's figures (Fig. 4): a partition, the agents' trajectories, the cost over time.
///
/// Each picture is drawn off screen with OSMesa (no display, window system or GPU) at
/// `supersample` times the requested size and box-filtered down, which antialiases fills and lines
/// alike; text is FreeType, composited on the final image. Drawing is single-threaded in a fixed
/// order (cells in cell order, then edges, then agents), so the same input gives the same pixels
/// and, through `encode_png`, the same bytes, whatever the machine's thread count (see
/// src/render/gl_canvas.cpp for the OSMesa driver settings).
///
/// Thread-safety: every function may be called from any thread; the OpenGL work is serialised
/// on one process-wide OSMesa context.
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
  int width = 1024;
  int height = 1024;
  /// Canvas oversampling per axis (1..8); lowered automatically so that the canvas side stays
  /// within 16384.
  int supersample = 2;
  Rgb background{255, 255, 255};
  Rgb edge_colour{55, 55, 60};        ///< cell edges
  Rgb outline_colour{0, 0, 0};        ///< the region's boundary
  Rgb agent_colour{0, 0, 0};          ///< agent dots, trajectory start points
  Rgb trajectory_colour{30, 90, 210}; ///< the paper's blue curves
  Rgb final_colour{220, 30, 30};      ///< the paper's red circles at the final positions
  Rgb curve_colour{30, 90, 210};      ///< the cost curve
  Rgb axis_colour{0, 0, 0};           ///< axes, ticks and labels
  double edge_width = 2.5;
  double outline_width = 3.5;
  double agent_radius = 6.0;
  double start_radius = 4.0;
  double trajectory_width = 2.0;
  double final_radius = 9.0;
  double final_ring_width = 2.5;
  double curve_width = 3.0;
  double axis_width = 2.0;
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
/// @throws InvalidInput  for a style whose size or margin is out of range.
WorldFrame world_frame(const ConvexPolygon& region, const FigureStyle& style = {});

/// Greedy graph colouring of the cells over `adjacency()`, in cell order: cell c gets the
/// smallest colour index not taken by an adjacent cell of lower index. Deterministic; adjacent
/// cells differ.
std::vector<int> cell_colouring(const OrderKDiagram& diagram);
/// The fill of colour index i: twelve pastel colours, then further pastel hues.
Rgb pastel_colour(int index);

/// Agents' positions over time: positions[s][i] is agent i at times[s]. Every step has the same
/// number of agents.
struct Trajectories {
  std::vector<double> times;
  std::vector<Points> positions;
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
Image render_partition(const OrderKDiagram& diagram, const FigureStyle& style = {},
                       const PartitionPicture& picture = {});

/// Fig. 4 (b): the region's outline, one curve per agent through its positions, the start
/// positions as dots and the final positions as circles.
/// @throws InvalidInput  for no steps or steps of differing agent counts.
Image render_trajectories(const ConvexPolygon& region, const Trajectories& trajectories,
                          const FigureStyle& style = {});

/// The cost over time: H[s] at t[s], t increasing.
struct CostSeries {
  std::vector<double> t;
  std::vector<double> H;
};
struct CostPlotOptions {
  bool log_scale = false;  ///< logarithmic H axis (every H must then be > 0)
  std::string x_label = "t";
  std::string y_label = "H";
};

/// Where the cost plot puts things: the plot rectangle in pixels and its data ranges.
struct CostPlotLayout {
  double left = 0, right = 0, top = 0, bottom = 0;  ///< plot rectangle, pixel coordinates
  double t_min = 0, t_max = 1;
  double h_min = 0, h_max = 1;                       ///< of log10(H) when log_scale
  bool log_scale = false;
  std::vector<double> t_ticks, h_ticks;              ///< tick values (h of log10 H if log)
  /// Continuous pixel coordinates of the point (t, H).
  Vec2 to_pixel(double t, double H) const;
};
/// @throws InvalidInput  for fewer than one sample, sizes that differ, non-finite values,
///                       decreasing t, or H <= 0 with log_scale.
CostPlotLayout cost_plot_layout(const CostSeries& cost, const CostPlotOptions& options = {},
                                const FigureStyle& style = {});

/// Fig. 4 (d): H against t, with a box, ticks and tick labels, axis labels.
Image render_cost(const CostSeries& cost, const CostPlotOptions& options = {},
                  const FigureStyle& style = {});

/// What a run hands over for its pictures.
struct RunFigures {
  const OrderKDiagram* initial = nullptr;   ///< partition at t = 0
  const OrderKDiagram* final = nullptr;     ///< partition at the last step
  Trajectories trajectories;
  CostSeries cost;
  const Density* density = nullptr;         ///< shaded under the partitions if not nullptr
};

/// Writes `dir`/partition_initial.png, trajectories.png, partition_final.png, cost.png
/// (INTERFACES.md, "run output directory"), each whole or not at all. `dir` must exist.
/// @throws io::IoError  a file cannot be written.  @throws InvalidInput  as the render_* do.
void write_run_figures(const std::string& dir, const RunFigures& figures,
                       const FigureStyle& style = {}, const CostPlotOptions& cost_options = {});

/// "frame_00042.png" for index 42 (five digits at least).
std::string frame_file_name(int index);

/// Writes `dir`/frames/frame_NNNNN.png (creating `dir`/frames): the partition of one written
/// step, with the trail so far if `picture.trail` is set.
/// @throws io::IoError  the folder or the file cannot be written.
void write_frame(const std::string& dir, int index, const OrderKDiagram& diagram,
                 const FigureStyle& style = {}, const PartitionPicture& picture = {});

}  // namespace hovcov::render
