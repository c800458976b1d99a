// SPDX-License-Identifier: GPL-3.0-or-later
// The io tests' one check of a located error: `parse` must throw a ScenarioError at line:column
// whose message contains `fragment`. Returns the error for checks of one's own (the file, the
// prefix of what()), or nothing when none was thrown (the failure is already reported).
#pragma once

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "hovcov/io/error.hpp"

namespace hovcov::io::test {

/// @param parse     callable that should throw
/// @param input     shown when it does not throw
/// @param line      expected line (1-based)
/// @param column    expected column (1-based); 0: not checked
/// @param fragment  a part of the expected message
template <class Parse>
std::optional<ScenarioError> expect_located_error(Parse&& parse, const std::string& input, int line, int column,
                                                  const std::string& fragment) {
  try {
    parse();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    if (column > 0) {
      EXPECT_EQ(e.column(), column) << e.what();
    }
    EXPECT_NE(e.message().find(fragment), std::string::npos)
        << "message '" << e.message() << "' lacks '" << fragment << "'";
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << input;
  return std::nullopt;
}

}  // namespace hovcov::io::test
