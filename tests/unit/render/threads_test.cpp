// SPDX-License-Identifier: GPL-3.0-or-later
// llvmpipe's rasterising threads do not change a pixel: the same pictures rendered in separate
// processes with LP_NUM_THREADS = 0, 1 and 2 (Mesa reads it once per process, when the first
// context is created) have the same PNG bytes. The test runs itself as the child: with
// HOVCOV_RENDER_THREADS_OUT set it only writes the pictures there, and how many llvmpipe
// threads the process has (which shows that the environment's value took effect).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/render/image.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOutVariable = "HOVCOV_RENDER_THREADS_OUT";
constexpr const char* kTestName = "LlvmpipeThreads.SameBytesForAnyThreadCount";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The threads of this process that llvmpipe named "llvmpipe-<i>" (its rasterisers).
int llvmpipe_threads() {
  int n = 0;
  for (const auto& task : fs::directory_iterator("/proc/self/task")) {
    if (slurp(task.path() / "comm").rfind("llvmpipe-", 0) == 0) ++n;
  }
  return n;
}

// The child: a partition of about 10^4 cells, one shaded by a density with translucent cells and
// a trail, trajectories with rings, and a cost plot.
void write_pictures(const fs::path& dir) {
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points sites(3333);
  for (Vec2& p : sites) p = Vec2(u(rng), u(rng));
  const OrderKDiagram big(sites, square, 2);
  ASSERT_GT(big.cells().size(), 9000u);
  write_png((dir / "partition.png").string(), render_partition(big));

  Points few(sites.begin(), sites.begin() + 40);
  const OrderKDiagram small(few, square, 2);
  Trajectories tr;
  for (int s = 0; s < 30; ++s) {
    tr.times.push_back(s);
    Points step;
    for (const Vec2& p : few) step.push_back(p + 0.004 * s * (Vec2(0.5, 0.5) - p));
    tr.positions.push_back(step);
  }
  const GaussianMixture density({{1.0, Vec2(0.3, 0.6), Eigen::Matrix2d::Identity() * 0.02},
                                 {0.5, Vec2(0.7, 0.3), Eigen::Matrix2d::Identity() * 0.01}});
  PartitionPicture shaded;
  shaded.density = &density;
  shaded.trail = &tr;
  write_png((dir / "shaded.png").string(), render_partition(small, {}, shaded));
  write_png((dir / "trajectories.png").string(), render_trajectories(square, tr));
  CostSeries cost;
  for (int i = 0; i < 400; ++i) {
    cost.t.push_back(0.05 * i);
    cost.H.push_back(3.0 * std::exp(-0.2 * i * 0.05) + 0.1 * std::sin(i * 0.3));
  }
  write_png((dir / "cost.png").string(), render_cost(cost));
  std::ofstream((dir / "threads.txt").string()) << llvmpipe_threads();
}

TEST(LlvmpipeThreads, SameBytesForAnyThreadCount) {
  if (const char* out = std::getenv(kOutVariable)) {
    write_pictures(out);
    return;
  }
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path root = fs::temp_directory_path() / ("hovcov_render_threads_" + std::to_string(::getpid()));
  const std::string names[] = {"partition.png", "shaded.png", "trajectories.png", "cost.png"};
  for (const char* threads : {"0", "1", "2"}) {
    const fs::path dir = root / threads;
    fs::create_directories(dir);
    const std::string command = std::string("LP_NUM_THREADS=") + threads + " " + kOutVariable + "='" +
                                dir.string() + "' '" + self.string() + "' --gtest_filter=" + kTestName +
                                " > '" + (dir / "log.txt").string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << slurp(dir / "log.txt");
    EXPECT_EQ(slurp(dir / "threads.txt"), threads) << "llvmpipe threads with LP_NUM_THREADS=" << threads;
  }
  for (const std::string& name : names) {
    const std::string zero = slurp(root / "0" / name);
    ASSERT_GT(zero.size(), 1000u) << name;
    EXPECT_TRUE(slurp(root / "1" / name) == zero) << name << ": LP_NUM_THREADS=1 differs from 0";
    EXPECT_TRUE(slurp(root / "2" / name) == zero) << name << ": LP_NUM_THREADS=2 differs from 0";
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace hovcov::render
