// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The progress of a run on stderr: on a terminal one line redrawn in place (a bar, the percentage
/// of simulated time, t, H and the time left, estimated from the wall time per unit of simulated
/// time so far); otherwise about ten plain lines. Nothing with --quiet.
#include <chrono>

namespace hovcov::cli {

class Progress {
 public:
  /// @param quiet    print nothing
  /// @param t_start  simulated time the run (or its resumed part) starts at
  /// @param t_end    simulated time it ends at
  Progress(bool quiet, double t_start, double t_end);
  /// Reports the state at simulated time t (prints when a report is due).
  void step(double t, double H, double max_speed);
  /// Ends the redrawn line (on a terminal) before a final message.
  void finish();

 private:
  bool quiet_;
  bool terminal_;
  double t_start_, t_end_;
  double report_every_, next_report_;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

}  // namespace hovcov::cli
