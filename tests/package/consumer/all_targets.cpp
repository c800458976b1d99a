// SPDX-License-Identifier: GPL-3.0-or-later
// Links hovcov::core, hovcov::io and hovcov::render: loads a scenario written here, evaluates
// it, writes the partition JSON and a PNG of the partition into the directory argv[1].
// Exit status 1 if a check fails.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <hovcov/hovcov.hpp>
#include <hovcov/io/output_file.hpp>
#include <hovcov/io/partition_json.hpp>
#include <hovcov/io/scenario_loader.hpp>
#include <hovcov/io/scenario_objects.hpp>
#include <hovcov/render/figures.hpp>
#include <hovcov/render/image.hpp>

int run(int argc, char** argv) {
  using namespace hovcov;
  if (argc != 2) {
    std::fprintf(stderr, "usage: all_targets OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  bool ok = true;
  const auto check = [&ok](bool passed, const char* what) {
    if (!passed) std::fprintf(stderr, "all_targets: check failed: %s\n", what);
    ok = ok && passed;
  };

  const io::Scenario s = io::parse_scenario(
      "region:\n"
      "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
      "order: 2\n"
      "agents:\n"
      "  random: {count: 9, seed: 3}\n",
      out / "consumer.yaml");
  const OrderKDiagram diagram(s.agents.positions, s.region_polygon(), s.order);
  const coverage::Evaluation e =
      coverage::evaluate(diagram, *io::make_density(s), *io::make_cost(s));
  double mass = 0.0;
  for (double m : e.mass_W) mass += m;
  check(std::abs(mass - 2.0) < 1e-12, "sum of M_W = k |Q| for phi = 1");

  io::write_output((out / "partition.json").string(), io::partition_json(diagram));
  std::ifstream json(out / "partition.json");
  std::stringstream text;
  text << json.rdbuf();
  check(text.str().find("\"order\": 2") != std::string::npos, "partition.json has the order");

  render::FigureStyle style;
  style.width = style.height = 128;
  const render::Image image = render::render_partition(diagram, style);
  render::write_png((out / "partition.png").string(), image);
  std::ifstream png(out / "partition.png", std::ios::binary);
  std::stringstream bytes;
  bytes << png.rdbuf();
  const render::Image back = render::decode_png(bytes.str());
  check(back.width() == 128 && back.height() == 128 && back.pixels() == image.pixels(),
        "partition.png decodes to the rendered pixels");

  // A bad scenario is reported with its place.
  try {
    io::parse_scenario(
        "region: {polygon: [[0, 0], [1, 0], [1, 1]]}\norder: x\nagents: {random: {count: 5, seed: 1}}\n",
        "bad.yaml");
    check(false, "a bad scenario throws");
  } catch (const io::ScenarioError& error) {
    check(std::string(error.what()).rfind("bad.yaml:2:", 0) == 0, error.what());
  }
  std::printf("all_targets: %zu cells, sum M_W = %.12f, %s\n", diagram.cells().size(), mass,
              ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "all_targets: %s\n", e.what());
    return 1;
  }
}
