// SPDX-License-Identifier: GPL-3.0-or-later
// The progress line of a run (progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace hovcov::cli {

namespace {

// "2h 05m", "3m 07s", "12s".
std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char b[48];
  if (s >= 3600) {
    std::snprintf(b, sizeof b, "%ldh %02ldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(b, sizeof b, "%ldm %02lds", s / 60, s % 60);
  } else {
    std::snprintf(b, sizeof b, "%lds", s);
  }
  return b;
}

}  // namespace

Progress::Progress(bool quiet, double t_start, double t_end)
    : quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0), t_start_(t_start), t_end_(t_end),
      start_(std::chrono::steady_clock::now()) {
  report_every_ = (t_end - t_start) / (terminal_ ? 100.0 : 10.0);
  next_report_ = t_start + report_every_;
}

void Progress::step(double t, double H, double max_speed) {
  if (quiet_ || t < next_report_ || !(report_every_ > 0.0)) return;
  while (next_report_ <= t) next_report_ += report_every_;
  if (!terminal_) {
    std::cerr << "hovcov-sim: t = " << t << "  H = " << H << "  max speed = " << max_speed << std::endl;
    return;
  }
  const double done = t_end_ > 0 ? std::min(1.0, t / t_end_) : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = (t - t_start_) > 0 ? elapsed / (t - t_start_) : 0.0;  // wall s per unit t
  const int filled = static_cast<int>(done * 30.0);
  std::cerr << "\rhovcov-sim: [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(30 - filled), '.') << "] "
            << static_cast<int>(done * 100.0) << "%  t = " << t << "  H = " << H << "  "
            << duration(rate * (t_end_ - t)) << " left   " << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) std::cerr << "\n";
  drawn_ = false;
}

}  // namespace hovcov::cli
