// SPDX-License-Identifier: GPL-3.0-or-later
// agents.file: the CSV reader (valid forms, every broken form with FILE:LINE:COLUMN), the
// scenario key (relative path, exclusive with positions/random, agents outside the region with
// the CSV's line), and TextBuffer's shortest round-trip doubles against nlohmann::json's layout
// and against round-tripping through from_chars.
#include "hovcov/io/positions_csv.hpp"

#include <charconv>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/text_buffer.hpp"
#include "located_error.hpp"

namespace hovcov::io {
namespace {

class Dir {
 public:
  Dir() : path_(std::filesystem::temp_directory_path() / ("hovcov_csv_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~Dir() { std::filesystem::remove_all(path_); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void expect_csv_error(const std::string& text, int line, int column, const std::string& fragment) {
  const Dir dir;
  const auto file = dir.write("p.csv", text);
  const auto e = test::expect_located_error([&] { (void)read_positions_csv(file); }, text, line, column, fragment);
  if (!e) return;
  EXPECT_EQ(e->file(), file.string());
  EXPECT_EQ(e->message().rfind("agents.file: ", 0), 0u) << e->what();
}

TEST(PositionsCsv, ReadsEveryValidForm) {
  const Dir dir;
  const auto file = dir.write("p.csv", "\xEF\xBB\xBFx,y\r\n0.25,0.5\r\n\r\n 1e-3 ,\t-0 \n3,4");
  const PositionsCsv csv = read_positions_csv(file);
  ASSERT_EQ(csv.positions.size(), 3u);
  EXPECT_EQ(csv.positions[0], Vec2(0.25, 0.5));
  EXPECT_EQ(csv.positions[1], Vec2(1e-3, 0.0));
  EXPECT_EQ(csv.positions[2], Vec2(3, 4));
  EXPECT_EQ(csv.lines, (std::vector<int>{2, 4, 5}));
  // Every double round-trips through the writer and back.
  std::mt19937_64 rng(5);
  std::string text = "x , y\n";
  std::vector<double> values;
  for (int i = 0; i < 2000; ++i) {
    const double v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 200) - 100);
    values.push_back(v);
    text += shortest(v) + (i % 2 ? "\n" : ",");
  }
  const PositionsCsv many = read_positions_csv(dir.write("m.csv", text));
  ASSERT_EQ(many.positions.size(), 1000u);
  for (std::size_t i = 0; i < 1000; ++i) {
    EXPECT_EQ(many.positions[i].x(), values[2 * i]);
    EXPECT_EQ(many.positions[i].y(), values[2 * i + 1]);
  }
}

TEST(PositionsCsv, BrokenInputNamesFileLineAndColumn) {
  expect_csv_error("", 1, 1, "empty");
  expect_csv_error("\n\n", 1, 1, "empty");
  expect_csv_error("a,b\n1,2\n3,4\n", 1, 1, "header x,y");
  expect_csv_error("x;y\n1;2\n", 1, 1, "header x,y");
  expect_csv_error("x,y\n0.1,0.2\n0.3\n", 3, 4, "found one");
  expect_csv_error("x,y\n0.1,0.2,0.3\n", 2, 8, "found more");
  expect_csv_error("x,y\n0.1,0.2\nabc,0.3\n", 3, 1, "x = 'abc' is not a number");
  expect_csv_error("x,y\n0.1,0.2\n0.3,  0.4z\n", 3, 7, "y = '0.4z' is not a number");
  expect_csv_error("x,y\n0.1,0.2\n+0.3,0.4\n", 3, 1, "not a number");
  expect_csv_error("x,y\n0.1,0.2\n0.3,\n", 3, 5, "y is empty");
  expect_csv_error("x,y\n0.1,0.2\n1e999,0.4\n", 3, 1, "out of the range");
  expect_csv_error("x,y\n0.1,0.2\nnan,0.4\n", 3, 1, "not finite");
  expect_csv_error("x,y\n0.1,inf\n0.2,0.3\n", 2, 5, "not finite");
  expect_csv_error("x,y\n0.5,0.5\n", 2, 1, "at least 2 agents (got 1)");
  expect_csv_error("x,y\n", 1, 1, "at least 2 agents (got 0)");
  EXPECT_THROW(read_positions_csv("/nonexistent/hovcov/p.csv"), IoError);
  EXPECT_THROW(read_positions_csv(std::filesystem::temp_directory_path()), IoError);  // a directory
  EXPECT_THROW(read_positions_csv("/dev/zero"), IoError);                              // never ends
}

const char* kRegion =
    "region:\n"
    "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
    "order: 1\n";

TEST(PositionsCsv, ScenarioKeyAgentsFile) {
  const Dir dir;
  dir.write("pos.csv", "x,y\n0.25,0.25\n0.75,0.5\n0.5,0.75\n");
  const auto yaml = dir.write("s.yaml", std::string(kRegion) + "agents:\n  file: pos.csv\n");
  const Scenario s = load_scenario(yaml);
  EXPECT_EQ(s.agents.source, AgentSource::file);
  EXPECT_EQ(s.agents.file, dir.path() / "pos.csv");
  ASSERT_EQ(s.num_agents(), 3);
  EXPECT_EQ(s.agents.positions[2], Vec2(0.5, 0.75));

  // Outside the region: the CSV's own line.
  dir.write("out.csv", "x,y\n0.25,0.25\n\n1.5,0.5\n");
  try {
    load_scenario(dir.write("o.yaml", std::string(kRegion) + "agents:\n  file: out.csv\n"));
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), (dir.path() / "out.csv").string());
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.message().find("agent 1 lies outside the region"), std::string::npos) << e.what();
  }
  // A missing file: the scenario's key, and the path.
  try {
    load_scenario(dir.write("m.yaml", std::string(kRegion) + "agents:\n  file: missing.csv\n"));
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 9);
    EXPECT_NE(e.message().find("missing.csv"), std::string::npos) << e.what();
  }
  // One source only.
  try {
    load_scenario(dir.write("b.yaml", std::string(kRegion) +
                                          "agents:\n  random: {count: 3, seed: 1}\n  file: pos.csv\n"));
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.message().find("not several"), std::string::npos) << e.what();
  }
}

// TextBuffer writes the same text as nlohmann::json wherever both are shortest, and every text
// reads back to the same double.
TEST(TextBuffer, ShortestRoundTripInNlohmannLayout) {
  std::mt19937_64 rng(11);
  int same = 0;
  const int total = 20000;
  for (int i = 0; i < total; ++i) {
    double v;
    switch (i % 4) {
      case 0: v = std::uniform_real_distribution<double>(0, 1)(rng); break;
      case 1: v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 120) - 60); break;
      case 2: v = static_cast<double>(static_cast<long long>(rng() % 2000000) - 1000000); break;
      default: {
        const std::uint64_t bits = rng();
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) v = 1.5;
      }
    }
    const std::string mine = shortest(v);
    double back = 0;
    const auto r = std::from_chars(mine.data(), mine.data() + mine.size(), back);
    ASSERT_EQ(r.ec, std::errc()) << mine;
    EXPECT_EQ(back, v + 0.0) << mine;
    const std::string theirs = nlohmann::json(v + 0.0).dump();
    if (mine == theirs) {
      ++same;
    } else {
      EXPECT_LE(mine.size(), theirs.size()) << mine << " vs " << theirs;  // never longer
    }
  }
  EXPECT_GT(same, total * 99 / 100);
  EXPECT_EQ(shortest(0.0), "0.0");
  EXPECT_EQ(shortest(-0.0), "0.0");
  EXPECT_EQ(shortest(1.0), "1.0");
  EXPECT_EQ(shortest(1e14), "100000000000000.0");
  EXPECT_EQ(shortest(1e15), "1e+15");
  EXPECT_EQ(shortest(123456789012345.0), "123456789012345.0");
  EXPECT_EQ(shortest(1e-4), "0.0001");
  EXPECT_EQ(shortest(1e-5), "1e-05");
  EXPECT_EQ(shortest(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(shortest(0.1), "0.1");
  TextBuffer b;
  EXPECT_THROW(b.number(std::nan(""), "H"), hovcov::InvalidInput);
  EXPECT_THROW(b.number(INFINITY), hovcov::InvalidInput);
}

}  // namespace
}  // namespace hovcov::io

namespace hovcov::io {
namespace {

// plain_number writes std::to_chars' own shortest form (the CSV outputs' bytes), reads back
// to the same double, and keeps non-finite values; clear() starts a new document.
TEST(TextBuffer, PlainNumberIsToCharsShortest) {
  std::mt19937_64 rng(13);
  TextBuffer b;
  for (int i = 0; i < 2000; ++i) {
    double v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 80) - 40);
    if (i == 0) v = 0.0;
    if (i == 1) v = 1e-5;
    b.clear();
    b.plain_number(v);
    const std::string text(b.view());
    char expected[32];
    const auto r = std::to_chars(expected, expected + sizeof expected, v);
    ASSERT_EQ(text, std::string(expected, r.ptr));
    double back = 1;
    std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_EQ(back, v) << text;
  }
  b.clear();
  b.plain_number(0.0) << ',';
  b.plain_number(1e-5) << ',';
  b.plain_number(std::nan("")) << ',';
  b.integer(42);
  EXPECT_EQ(b.view(), "0,1e-05,nan,42");
}

}  // namespace
}  // namespace hovcov::io
