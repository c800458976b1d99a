// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's Fig. 4 from data/scenarios/paper_order2_50.yaml, for people to look at: a small
// stand-in simulation (until hovcov-sim run exists) hands plain data to write_run_figures.
//
// The flow is the paper's gradient controller for the sum of squared distances under a uniform
// density: H = sum_cells sum_{t in T} int_cell |q - p_t|^2, dH/dp_i = 2 M_Wi (p_i - C_Wi), with
// M_Wi, C_Wi the area and centroid of W_i (the union of the cells containing i), integrated with
// the scenario's RK4 step to its t_end. The pictures go to $HOVCOV_FIGURE_DIR (kept there for
// people to look at), or to a temporary folder that the test removes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/render/figures.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

// int over the convex polygon of |q - p|^2 (fan of triangles; exact for the polygon).
double second_moment(const Points& poly, const Vec2& p) {
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const Vec2 a = poly[0] - p, b = poly[i] - p, c = poly[i + 1] - p;
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y());
    sum += area / 6.0 * (a.squaredNorm() + b.squaredNorm() + c.squaredNorm() + a.dot(b) + b.dot(c) + c.dot(a));
  }
  return sum;
}

double cost(const OrderKDiagram& d) {
  double h = 0.0;
  for (const OrderKCell& cell : d.cells()) {
    for (int t : cell.sites) h += second_moment(cell.polygon, d.sites()[static_cast<std::size_t>(t)]);
  }
  return h;
}

Points velocity(const Points& p, const ConvexPolygon& region, int order, double gain) {
  const OrderKDiagram d(p, region, order);
  Points v(p.size(), Vec2::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) {
    double mass = 0.0;
    Vec2 moment = Vec2::Zero();
    for (int c : d.cells_of(static_cast<int>(i))) {
      const OrderKCell& cell = d.cells()[static_cast<std::size_t>(c)];
      mass += cell.area;
      moment += cell.area * cell.centroid;
    }
    v[i] = -gain * 2.0 * (mass * p[i] - moment);
  }
  return v;
}

Points axpy(const Points& p, double h, const Points& v) {
  Points out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i] + h * v[i];
  return out;
}

TEST(PaperFigure4, WritesTheFourPictures) {
  // The data directory from the build (__FILE__ is relative when ccache's base_dir is set).
  const fs::path scenario_file = fs::path(HOVCOV_DATA_DIR) / "scenarios/paper_order2_50.yaml";
  const io::Scenario scenario = io::load_scenario(scenario_file);
  const ConvexPolygon region = scenario.region_polygon();
  const int k = scenario.order;
  const double dt = 0.05, t_end = 50.0, gain = 1.0;  // the scenario's integrator and controller

  Trajectories trajectories;
  CostSeries series;
  Points p = scenario.agents.positions;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s <= steps; ++s) {
    const double t = s * dt;
    trajectories.times.push_back(t);
    trajectories.positions.push_back(p);
    series.t.push_back(t);
    series.H.push_back(cost(OrderKDiagram(p, region, k)));
    if (s == steps) break;
    const Points k1 = velocity(p, region, k, gain);
    const Points k2 = velocity(axpy(p, dt / 2, k1), region, k, gain);
    const Points k3 = velocity(axpy(p, dt / 2, k2), region, k, gain);
    const Points k4 = velocity(axpy(p, dt, k3), region, k, gain);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  EXPECT_LT(series.H.back(), series.H.front());

  const OrderKDiagram initial(trajectories.positions.front(), region, k);
  const OrderKDiagram final(trajectories.positions.back(), region, k);
  RunFigures run;
  run.initial = &initial;
  run.final = &final;
  run.trajectories = trajectories;
  run.cost = series;
  const char* env = std::getenv("HOVCOV_FIGURE_DIR");
  const bool keep = env && *env;
  const fs::path dir = keep ? fs::path(env)
                            : fs::temp_directory_path() / ("hovcov-paper-figures-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_run_figures(dir.string(), run);
  for (const char* name : {"partition_initial.png", "trajectories.png", "partition_final.png", "cost.png"}) {
    std::ifstream in(dir / name, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const Image im = decode_png(ss.str());
    EXPECT_EQ(im.width(), 1024) << name;
  }
  // The log-scale option on H - 0.999 H(t_end), which shows the rate of convergence.
  for (double& h : series.H) h -= series.H.back() * 0.999;
  write_png((dir / "cost_log.png").string(), render_cost(series, {true, "t", "H \u2212 H(50)"}));
  EXPECT_TRUE(fs::exists(dir / "cost_log.png"));
  if (!keep) fs::remove_all(dir);
}

}  // namespace
}  // namespace hovcov::render
