// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Progress of long commands (evaluate, sweep) on stderr: a bar with rate and ETA when stderr is a
// terminal, one plain line per finished item otherwise, nothing when quiet.
#include <chrono>
#include <string>

namespace tiltrotor::cli {

class Progress {
 public:
  /// `total` items of `what` (e.g. "runs"); quiet: print nothing.
  Progress(long total, std::string what, bool quiet);
  /// One more item finished; `label` names it (plain mode prints it).
  void Step(const std::string& label) { Set(done_ + 1, label); }
  /// `done` items finished so far (for progress in units, e.g. seconds of a simulated flight).
  void Set(long done, const std::string& label);
  /// Whether anything was shown (Set or Step was called).
  bool shown() const { return shown_; }
  /// End the bar (newline) and print the elapsed time.
  void Finish();

 private:
  long total_, done_ = 0;
  std::string what_;
  bool quiet_, tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tiltrotor::cli
