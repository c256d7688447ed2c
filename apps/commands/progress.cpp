// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace tiltrotor::cli {

Progress::Progress(long total, std::string what, bool quiet)
    : total_(total), what_(std::move(what)), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void Progress::Set(long done, const std::string& label) {
  done_ = done;
  shown_ = true;
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::fputs(fmt::format("\r[{}{}] {}/{} {} {:.1f}/s ETA {:.0f} s  {:<30.30}", std::string(filled, '#'),
                           std::string(kWidth - filled, '.'), done_, total_, what_, rate, eta, label)
                   .c_str(),
               stderr);
  } else {
    std::fputs(fmt::format("{}/{} {}: {}\n", done_, total_, what_, label).c_str(), stderr);
  }
  std::fflush(stderr);
}

void Progress::Finish() {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fputs(fmt::format("{}{} {} in {:.1f} s\n", tty_ ? "\n" : "", done_, what_, elapsed).c_str(), stderr);
}

}  // namespace tiltrotor::cli
