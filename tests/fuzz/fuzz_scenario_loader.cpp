// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the scenario loader on raw YAML bytes.
//
// In: any bytes, parsed as the content of "fuzz.yaml". Out: nothing; the target aborts when the
// loader breaks its contract (scenario_loader.hpp): it must either return a scenario that obeys
// the documented invariants or throw ScenarioError located at a 1-based line:column of the file.
// Any other exception, a crash or a sanitizer report is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_scenario_loader: contract broken: %s\n", what.c_str());
  std::abort();
}

void check_scenario(const hovcov::io::Scenario& s) {
  const int n = s.num_agents();
  if (n < 2) fail("fewer than 2 agents accepted");
  if (s.order < 1 || s.order > n - 1) fail("order outside 1..n-1 accepted");
  const hovcov::Region q = s.region_shape();  // documented: cannot fail once loaded
  if (!(q.area() > 0) || !std::isfinite(q.area())) fail("region without a finite positive area");
  for (const hovcov::Vec2& p : s.agents.positions) {
    if (!p.allFinite()) fail("non-finite agent position");
    if (!q.contains(p)) fail("agent outside the region accepted");
  }
  if (!(s.integrator.dt > 0) || !(s.integrator.t_end > 0) || !(s.integrator.tolerance > 0))
    fail("non-positive integrator value accepted");
  if (!(s.controller.gain > 0)) fail("non-positive controller gain accepted");
  if (s.output.every < 1) fail("output.every < 1 accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view yaml(reinterpret_cast<const char*>(data), size);
  try {
    const hovcov::io::Scenario s = hovcov::io::parse_scenario(yaml, "fuzz.yaml");
    check_scenario(s);
    // Building the objects may still reject values (documented), but only as ScenarioError.
    // A raster would read whatever file the bytes name (even /dev/zero): not fuzzed here.
    if (s.density.type != hovcov::io::DensityType::raster) (void)hovcov::io::make_density(s);
    (void)hovcov::io::make_cost(s);
  } catch (const hovcov::io::ScenarioError& e) {
    if (e.line() < 1 || e.column() < 1) fail(std::string("bad location in: ") + e.what());
    if (std::string_view(e.what()).substr(0, 10) != "fuzz.yaml:")
      fail(std::string("message does not start with the file: ") + e.what());
    if (e.message().empty()) fail("empty message");
  }
  // Anything else (std::exception, InvalidInput, IoError) escapes and libFuzzer reports it.
  return 0;
}
