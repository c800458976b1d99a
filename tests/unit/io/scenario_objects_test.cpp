// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/scenario_objects.hpp: the density and cost a scenario describes, and every
// bad input reported at the key's line:column with the key path (through the loader, and for
// specs changed in code, through make_density / make_cost themselves).
#include "hovcov/io/scenario_objects.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <unistd.h>

#include "hovcov/density/raster_density.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_yaml.hpp"

namespace hovcov::io {
namespace {

namespace fs = std::filesystem;

const std::string kHead =
    "region:\n"
    "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
    "order: 2\n"
    "agents:\n"
    "  positions: [[0.25, 0.25], [0.75, 0.5], [0.5, 0.75], [0.2, 0.8]]\n";  // 5 lines

const std::string kMixture =
    "density:\n"                                                              // line 6
    "  type: gaussian_mixture\n"                                              // 7
    "  components:\n"                                                         // 8
    "    - {weight: 0.7, mean: [0.3, 0.6], cov: [[0.05, 0.01], [0.01, 0.08]]}\n"  // 9
    "    - {weight: 0.3, mean: [0.8, 0.2], cov: [[0.02, 0], [0, 0.02]]}\n";       // 10

// A scratch directory for image files, removed at the end.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("hovcov_objects_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name, std::ios::binary) << content;
    return path_ / name;
  }

 private:
  fs::path path_;
};

// 1-based column of `needle` on 1-based `line` of `text`.
int column_of(const std::string& text, int line, const std::string& needle) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  const std::size_t at = text.substr(start, end - start).find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not on line " << line;
  return static_cast<int>(at) + 1;
}

template <class Error>
void expect_located(const Error& e, const fs::path& file, int line, int column,
                    const std::string& fragment) {
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_NE(e.message().find(fragment), std::string::npos)
      << "message '" << e.message() << "' lacks '" << fragment << "'";
  const std::string prefix =
      file.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

// Loading and building the density and cost of `yaml` must fail with a ScenarioError at
// `line`, the column of `needle` on it, with `fragment` in the message: whichever of the loader
// and make_density / make_cost catches it.
void expect_bad(const std::string& yaml, int line, const std::string& needle,
                const std::string& fragment, const fs::path& file = "dir/s.yaml") {
  try {
    const Scenario s = parse_scenario(yaml, file);
    make_density(s);
    make_cost(s);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const ScenarioError& e) {
    expect_located(e, file, line, column_of(yaml, line, needle), fragment);
  }
}

// ---- valid input -------------------------------------------------------------------------------

TEST(ScenarioObjects, UniformAndDefaultCost) {
  const Scenario s = parse_scenario(kHead, "s.yaml");
  const auto phi = make_density(s);
  EXPECT_TRUE(phi->is_uniform());
  EXPECT_EQ(phi->value(Vec2(0.3, 0.4)), 1.0);
  const auto f = make_cost(s);
  EXPECT_EQ(f->name(), "sum_sq");
  EXPECT_TRUE(f->is_sum_sq());
}

TEST(ScenarioObjects, GaussianMixtureValues) {
  const Scenario s = parse_scenario(kHead + kMixture, "s.yaml");
  const auto phi = make_density(s);
  EXPECT_FALSE(phi->is_uniform());
  // At the second mean: its own peak 0.3 / (2 pi 0.02) plus the first component's tail.
  const Vec2 q(0.8, 0.2);
  const Eigen::Matrix2d c0 = (Eigen::Matrix2d() << 0.05, 0.01, 0.01, 0.08).finished();
  const Vec2 d = q - Vec2(0.3, 0.6);
  const double first = 0.7 / (2 * std::numbers::pi * std::sqrt(c0.determinant())) *
                       std::exp(-0.5 * d.dot(c0.inverse() * d));
  EXPECT_NEAR(phi->value(q), 0.3 / (2 * std::numbers::pi * 0.02) + first, 1e-12);
}

TEST(ScenarioObjects, RasterRelativeToTheScenarioFile) {
  const TempDir dir;
  dir.write("img.pgm", "P2\n2 2\n4\n0 1\n2 4\n");
  const fs::path file = dir.path() / "s.yaml";
  const Scenario s = parse_scenario(
      kHead + "density: {type: raster, file: img.pgm, bounds: [[0, 0], [2, 2]]}\n", file);
  const auto phi = make_density(s);
  ASSERT_NE(phi->raster_grid(), nullptr);
  EXPECT_EQ(phi->value(Vec2(0.5, 1.5)), 0.0);   // row 0 at the top
  EXPECT_EQ(phi->value(Vec2(1.5, 1.5)), 0.25);
  EXPECT_EQ(phi->value(Vec2(0.5, 0.5)), 0.5);
  EXPECT_EQ(phi->value(Vec2(1.5, 0.5)), 1.0);
  EXPECT_EQ(phi->value(Vec2(2.5, 0.5)), 0.0);   // outside the bounds
}

TEST(ScenarioObjects, NamedCosts) {
  const Scenario pnorm = parse_scenario(kHead + "cost: {type: pnorm, p: 3}\n", "s.yaml");
  const auto f = make_cost(pnorm);
  const double d[] = {1.0, 2.0};
  EXPECT_NEAR(f->value(d), std::cbrt(9.0), 1e-15);
  EXPECT_EQ(make_cost(parse_scenario(kHead + "cost: {type: max}\n", "s.yaml"))->value(d), 2.0);
  EXPECT_EQ(make_cost(parse_scenario(kHead + "cost: {type: sum}\n", "s.yaml"))->value(d), 3.0);
  const auto radar =
      make_cost(parse_scenario(kHead + "cost: {type: bistatic_radar, K: 1.0e-3, pfa: 1.0e-4}\n", "s.yaml"));
  const double near[] = {1e-3, 1e-3};
  const double far[] = {10.0, 10.0};
  EXPECT_NEAR(radar->value(near), -1.0, 1e-12);   // P_D -> 1 next to the agents
  EXPECT_NEAR(radar->value(far), -1.0e-4, 1e-9);  // P_D -> pfa far away
}

TEST(ScenarioObjects, LoaderKeepsTheMarksOfTheKeys) {
  const std::string yaml = kHead + kMixture + "cost:\n  type: pnorm\n  p: 3\n";
  const Scenario s = parse_scenario(yaml, "s.yaml");
  EXPECT_EQ(s.density.mark.line, 7);
  EXPECT_EQ(s.density.type_mark.line, 7);
  EXPECT_EQ(s.density.type_mark.column, 9);
  EXPECT_EQ(s.density.components_mark.line, 9);
  const GaussianComponent& c1 = s.density.components[1];
  EXPECT_EQ(c1.weight_mark.line, 10);
  EXPECT_EQ(c1.weight_mark.column, column_of(yaml, 10, "0.3"));
  EXPECT_EQ(c1.mean_mark.column, column_of(yaml, 10, "[0.8"));
  EXPECT_EQ(c1.cov_mark.column, column_of(yaml, 10, "[[0.02"));
  EXPECT_EQ(s.cost.type_mark.line, 12);
  EXPECT_EQ(s.cost.p_mark.line, 13);
  EXPECT_EQ(s.cost.p_mark.column, 6);
  EXPECT_EQ(s.cost.K_mark.line, s.cost.mark.line);  // not given: the cost mapping's place
}

// ---- bad input through the loader and make_* ---------------------------------------------------

TEST(ScenarioObjects, BadMixtureValues) {
  const std::string head = kHead + "density:\n  type: gaussian_mixture\n  components:\n"
                                   "    - {mean: [0.5, 0.5], cov: [[0.1, 0], [0, 0.1]]}\n";
  expect_bad(head + "    - {weight: -1, mean: [0.2, 0.2], cov: [[0.1, 0], [0, 0.1]]}\n", 10, "-1",
             "density.components[1].weight: must be a positive number");
  expect_bad(head + "    - {mean: [0.2, 0.2], cov: [[0.1, 0.02], [0.03, 0.1]]}\n", 10, "[[0.1",
             "density.components[1].cov: must be symmetric");
  expect_bad(head + "    - {mean: [0.2, 0.2], cov: [[0.1, 0.2], [0.2, 0.1]]}\n", 10, "[[0.1",
             "density.components[1].cov: must be positive definite");
  expect_bad(head + "    - {mean: [0.2, 0.2], cov: [[0, 0], [0, 0]]}\n", 10, "[[0,",
             "density.components[1].cov: must be positive definite");
  expect_bad(head + "    - {mean: [0.2, 0.2], cov: [[-1, 0], [0, -1]]}\n", 10, "[[-1",
             "density.components[1].cov: must be positive definite");
}

TEST(ScenarioObjects, BadCostValues) {
  expect_bad(kHead + "cost: {type: pnorm, p: 0.5}\n", 6, "0.5", "cost.p: must be a number >= 1");
  expect_bad(kHead + "cost: {type: bistatic_radar, pfa: 0}\n", 6, "0}", "cost.pfa: must be a probability in (0, 1)");
  expect_bad(kHead + "cost: {type: bistatic_radar, pfa: 1.5}\n", 6, "1.5", "cost.pfa: must be a probability in (0, 1)");
  expect_bad(kHead + "cost: {type: bistatic_radar, K: 0}\n", 6, "0}", "cost.K: must be a positive number");
  expect_bad(kHead + "cost:\n  type: bistatic_radar\n  K: -2\n", 8, "-2", "cost.K: must be a positive number");
  std::string order3 = kHead;
  order3.replace(order3.find("order: 2"), 8, "order: 3");
  expect_bad(order3 + "cost: {type: bistatic_radar}\n", 6, "bistatic_radar",
             "cost.type: bistatic_radar needs order 2 (got order 3)");
}

TEST(ScenarioObjects, BadRasterContentIsAScenarioErrorAtTheFileKey) {
  const TempDir dir;
  const fs::path file = dir.path() / "s.yaml";
  const struct {
    const char* name;
    std::string content;
    const char* fragment;
  } cases[] = {
      {"zero.pgm", "P2\n2 2\n255\n0 0 0 0\n", "every pixel is zero"},
      {"negative.pgm", "P2\n2 2\n255\n1 -2 3 4\n", "density.file: image"},
      {"truncated.pgm", "P2\n4 4\n255\n1 2 3\n", "density.file: image"},
      {"above.pgm", "P2\n2 2\n10\n1 2 3 11\n", "density.file: image"},
      {"short.pgm", std::string("P5\n4 4\n255\n\x01\x02", 14), "density.file: image"},
      {"empty.pgm", "", "empty file"},
      {"text.pgm", "hello, not an image\n", "not a PGM (P2/P5) or PNG image"},
      {"fake.png", std::string("\x89PNG\r\n\x1a\n\x00\x00", 10), "density.file: image"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    dir.write(c.name, c.content);
    expect_bad(kHead + "density:\n  type: raster\n  file: " + c.name + "\n", 8, c.name, c.fragment, file);
  }
  dir.write("ok.pgm", "P2\n1 1\n1\n1\n");
  expect_bad(kHead + "density: {type: raster, file: ok.pgm, bounds: [[0, 0], [0, 1]]}\n", 6, "[[0, 0]",
             "density.bounds: must be", file);
}

TEST(ScenarioObjects, UnreadableRasterIsAnIoErrorAtTheFileKey) {
  const TempDir dir;
  const fs::path file = dir.path() / "s.yaml";
  fs::create_directories(dir.path() / "a_dir.pgm");
  for (const std::string name : {"missing.pgm", "a_dir.pgm"}) {
    SCOPED_TRACE(name);
    const std::string yaml = kHead + "density:\n  type: raster\n  file: " + name + "\n";
    const Scenario s = parse_scenario(yaml, file);
    try {
      make_density(s);
      ADD_FAILURE() << "no error";
    } catch (const ScenarioInputError& e) {
      expect_located(e, file, 8, 9, "density.file: image '" + (dir.path() / name).string() + "'");
      EXPECT_EQ(e.path(), (dir.path() / name).string());
      const IoError& io = e;  // the CLI's exit 3
      EXPECT_EQ(std::string(io.what()).rfind(file.string() + ":8:9: ", 0), 0u) << io.what();
    }
  }
}

// ---- specs changed in code: make_* check what the loader would have -----------------------------

TEST(ScenarioObjects, SpecsChangedInCodeAreCheckedAtTheirMarks) {
  const std::string yaml = kHead + kMixture +
                           "cost:\n  type: bistatic_radar\n  K: 1.0e-3\n  pfa: 1.0e-4\n";  // 11..14
  const fs::path file = "s.yaml";
  const Scenario base = parse_scenario(yaml, file);
  const auto density_error = [&](auto change, int line, const std::string& needle,
                                 const std::string& fragment) {
    Scenario s = base;
    change(s.density);
    try {
      make_density(s);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const ScenarioError& e) {
      expect_located(e, file, line, column_of(yaml, line, needle), fragment);
    }
  };
  density_error([](DensitySpec& d) { d.components[1].weight = -0.5; }, 10, "0.3",
                "density.components[1].weight: must be a finite number >= 0 (got -0.5)");
  density_error([](DensitySpec& d) { d.components[0].weight = std::numeric_limits<double>::quiet_NaN(); },
                9, "0.7", "density.components[0].weight");
  density_error([](DensitySpec& d) { d.components[1].cov(0, 1) = 0.5; }, 10, "[[0.02",
                "density.components[1].cov: covariance");
  density_error([](DensitySpec& d) { d.components[1].cov(0, 0) = -1; }, 10, "[[0.02",
                "not positive definite");
  density_error([](DensitySpec& d) { d.components[0].mean.x() = std::numeric_limits<double>::infinity(); },
                9, "[0.3", "density.components[0].mean: must be finite");
  density_error([](DensitySpec& d) { d.components[0].weight = d.components[1].weight = 0; }, 9,
                "- {weight: 0.7", "density.components: all weights are zero");
  density_error([](DensitySpec& d) { d.components.clear(); }, 9, "- {weight: 0.7",
                "density.components: needs at least one component");

  const auto cost_error = [&](auto change, int order, int line, const std::string& needle,
                              const std::string& fragment) {
    Scenario s = base;
    change(s.cost);
    try {
      make_cost(s.cost, order, file);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const ScenarioError& e) {
      expect_located(e, file, line, column_of(yaml, line, needle), fragment);
    }
  };
  const auto keep = [](CostSpec&) {};
  EXPECT_NO_THROW(make_cost(base.cost, 2, file));
  cost_error([](CostSpec& c) { c.K = 0; }, 2, 13, "1.0e-3", "cost.K: must be a finite positive number");
  cost_error([](CostSpec& c) { c.K = -1; }, 2, 13, "1.0e-3", "cost.K");
  cost_error([](CostSpec& c) { c.pfa = 1.0; }, 2, 14, "1.0e-4", "cost.pfa: must be a probability in (0, 1)");
  cost_error([](CostSpec& c) { c.pfa = -0.1; }, 2, 14, "1.0e-4", "cost.pfa");
  cost_error(keep, 3, 12, "bistatic_radar", "cost.type: cost 'bistatic_radar' needs order k = 2, got k = 3");
  cost_error(keep, 1, 12, "bistatic_radar", "needs order k = 2");
  cost_error(keep, 0, 12, "bistatic_radar", "cost.type: ");
  cost_error([](CostSpec& c) { c.type = CostType::pnorm; c.p = 0.5; }, 2, 12, "type:",
             "cost.p: must be a finite number >= 1 (got 0.5)");  // p not given: the cost mapping
}

}  // namespace
}  // namespace hovcov::io

// ---- density.type raster_sequence ------------------------------------------------------------

namespace hovcov::io {
namespace {

// A sequence of two 2x2 frames at t = 1 and t = 3 (lines 6..10).
std::string sequence_yaml(const std::string& first, const std::string& second, const std::string& t2 = "3") {
  return kHead + "density:\n  type: raster_sequence\n  frames:\n    - {t: 1, file: " + first + "}\n    - {t: " + t2 +
         ", file: " + second + "}\n";
}

TEST(ScenarioObjects, RasterSequenceIsReadOnceInterpolatedAndWrittenBack) {
  const TempDir dir;
  dir.write("a.pgm", "P2\n2 2\n4\n0 1\n2 4\n");
  dir.write("b.pgm", "P2\n2 2\n4\n4 3\n2 0\n");
  const fs::path file = dir.path() / "s.yaml";
  const Scenario s = parse_scenario(sequence_yaml("a.pgm", "b.pgm"), file);
  ASSERT_EQ(s.density.type, DensityType::raster_sequence);
  ASSERT_EQ(s.density.frames.size(), 2u);
  EXPECT_EQ(s.density.frames[1].file, dir.path() / "b.pgm");
  const std::unique_ptr<DensityOverTime> moving = make_density_over_time(s);
  ASSERT_NE(moving, nullptr);
  // Top-left pixel: 0 at t = 1, 1 at t = 3; at t = 2 the mean, 0.5; its rate 0.5 per unit time.
  const Vec2 top_left(0.25, 0.75);
  EXPECT_EQ(moving->at(0.0)->value(top_left), 0.0);
  EXPECT_DOUBLE_EQ(moving->at(2.0)->value(top_left), 0.5);
  EXPECT_DOUBLE_EQ(moving->rate(top_left, 2.0), 0.5);
  EXPECT_EQ(make_density(s)->value(Vec2(0.75, 0.25)), 1.0);  // phi at t = 0: the first frame's
  // scenario.yaml writes the frames back (absolute paths) and reads back the same.
  const Scenario back = parse_scenario(scenario_yaml(s), dir.path() / "again.yaml");
  ASSERT_EQ(back.density.frames.size(), 2u);
  EXPECT_EQ(back.density.frames[1].t, 3.0);
  EXPECT_EQ(back.density.frames[1].file, s.density.frames[1].file);
}

TEST(ScenarioObjects, BrokenRasterSequencesAreLocated) {
  const TempDir dir;
  dir.write("a.pgm", "P2\n2 2\n4\n0 1\n2 4\n");
  dir.write("wide.pgm", "P2\n3 2\n4\n0 1 2\n2 4 4\n");
  dir.write("zero.pgm", "P2\n2 2\n4\n0 0\n0 0\n");
  const fs::path file = dir.path() / "s.yaml";
  auto expect_scenario_error = [&](const std::string& yaml, int line, int column, const std::string& fragment) {
    try {
      const Scenario s = parse_scenario(yaml, file);
      (void)make_density_over_time(s);
      ADD_FAILURE() << "no error, expected " << fragment;
    } catch (const ScenarioInputError&) {
      ADD_FAILURE() << "an input error, expected " << fragment;
    } catch (const ScenarioError& e) {
      expect_located(e, file, line, column, fragment);
    }
  };
  const std::string seq = sequence_yaml("a.pgm", "wide.pgm");
  expect_scenario_error(seq, 10, column_of(seq, 10, "wide.pgm"),
                        "density.frames[1].file: the image is 3x2 pixels, frames[0]'s is 2x2");
  const std::string order = sequence_yaml("a.pgm", "a.pgm", "0.5");
  expect_scenario_error(order, 10, column_of(order, 10, "0.5"), "density.frames[1].t: must be a time after frames[0].t");
  const std::string zero = sequence_yaml("a.pgm", "zero.pgm");
  expect_scenario_error(zero, 10, column_of(zero, 10, "zero.pgm"), "density.frames[1].file: ");
  expect_scenario_error(kHead + "density:\n  type: raster_sequence\n  frames: [{t: 0, file: a.pgm}]\n", 8, 11,
                        "density.frames: needs at least 2 frames (got 1)");
  expect_scenario_error(kHead + "density:\n  type: raster_sequence\n  frames: [{t: 0}, {t: 1, file: a.pgm}]\n", 8, 12,
                        "density.frames[0].file: required key is missing");
  expect_scenario_error(kHead + "density:\n  type: raster_sequence\n", 7, 3, "density.frames: required key is missing");
  expect_scenario_error(kHead + "density:\n  type: raster\n  file: a.pgm\n"
                                "  frames: [{t: 0, file: a.pgm}, {t: 1, file: a.pgm}]\n", 9, 11,
                        "only density.type raster_sequence uses frames");
  // A frame that cannot be read: an input error (exit 3) at its file.
  const std::string missing = sequence_yaml("a.pgm", "missing.pgm");
  try {
    (void)make_density_over_time(parse_scenario(missing, file));
    ADD_FAILURE() << "no error";
  } catch (const ScenarioInputError& e) {
    expect_located(e, file, 10, column_of(missing, 10, "missing.pgm"), "density.frames[1].file: image '");
    EXPECT_EQ(e.path(), (dir.path() / "missing.pgm").string());
  }
}

}  // namespace
}  // namespace hovcov::io
