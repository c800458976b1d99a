// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme inputs for the scenario loader (issue 7): inputs found by fuzzing
// (tests/fuzz/fuzz_scenario_loader.cpp) that once hung or crashed, each a located ScenarioError.
#include <gtest/gtest.h>

#include <string>

#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"

namespace hovcov::io {
namespace {

::testing::AssertionResult fails_at(const std::string& yaml, int line, int column,
                                    const std::string& fragment) {
  try {
    (void)parse_scenario(yaml, "s.yaml");
  } catch (const ScenarioError& e) {
    if (e.line() == line && e.column() == column && e.message().find(fragment) != std::string::npos)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted";
}

// User sees: `hovcov-sim: error: s.yaml:1:1: invalid YAML: unexpected ','` at once. Found by the
// fuzzer (regressions/scenario_loader/yaml_cpp_loadall_loop_comma): yaml-cpp 0.7's LoadAll
// looped for ever, allocating until memory ran out, on a lone ','.
TEST(ExtremeInputs, LoneCommaIsInvalidYamlNotAHang) {
  EXPECT_TRUE(fails_at(",", 1, 1, "invalid YAML: unexpected ','"));
  EXPECT_TRUE(fails_at(",\x03", 1, 1, "invalid YAML: unexpected ','"));
  EXPECT_TRUE(fails_at("# a comment\n,\n", 2, 1, "invalid YAML: unexpected ','"));
}

// User sees: the documented messages for an empty file and for two documents, unchanged by the
// event pass that replaced LoadAll.
TEST(ExtremeInputs, EmptyAndMultiDocumentFiles) {
  EXPECT_TRUE(fails_at("", 1, 1, "empty scenario"));
  EXPECT_TRUE(fails_at("# only a comment\n", 1, 1, "empty scenario"));
  EXPECT_TRUE(fails_at("a: 1\n---\nb: 2\n---\nc: 3\n", 3, 1, "expected one YAML document (got 3)"));
}

}  // namespace
}  // namespace hovcov::io
