// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/trajectory_columns.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace tiltrotor {

void AddPositionErrorColumns(TrajectoryColumns* out) {
  TrajectoryColumns& t = *out;
  const auto column = [&](std::string_view name) -> const std::vector<double>* {
    const auto it = std::find(t.names.begin(), t.names.end(), name);
    return it == t.names.end() ? nullptr : &t.cols[static_cast<std::size_t>(it - t.names.begin())];
  };
  std::array<std::vector<double>, 3> error;
  std::vector<double> distance(t.rows, 0.0);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string axis(1, "xyz"[k]);
    const std::vector<double>* p = column(axis);
    const std::vector<double>* ref = column(fmt::format("ref_{}_N", axis));
    if (!ref) return;  // open loop: no reference, no error
    error[k].resize(t.rows);
    for (std::size_t i = 0; i < t.rows; ++i) {
      error[k][i] = (*p)[i] - (*ref)[i];
      distance[i] += error[k][i] * error[k][i];
    }
  }
  for (double& d : distance) d = std::sqrt(d);
  for (std::size_t k = 0; k < 3; ++k) {
    t.names.push_back(fmt::format("pos_err_{}_N", "xyz"[k]));
    t.cols.push_back(std::move(error[k]));
  }
  t.names.emplace_back("pos_err_m");
  t.cols.push_back(std::move(distance));
}

namespace {

/// The rows kept with `buckets` buckets (DecimateKeepingExtremes), in time order.
std::vector<std::size_t> BucketExtremes(const TrajectoryColumns& t, const std::vector<std::size_t>& columns, std::size_t buckets) {
  std::vector<bool> keep(t.rows, false);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * t.rows / buckets, end = (b + 1) * t.rows / buckets;
    keep[begin] = keep[end - 1] = true;
    for (std::size_t c : columns) {
      const std::vector<double>& col = t.cols[c];
      std::size_t lo = begin, hi = begin;
      for (std::size_t i = begin + 1; i < end; ++i) {
        if (!std::isfinite(col[lo]) || col[i] < col[lo]) lo = i;
        if (!std::isfinite(col[hi]) || col[i] > col[hi]) hi = i;
      }
      keep[lo] = keep[hi] = true;
    }
  }
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.rows; ++i)
    if (keep[i]) idx.push_back(i);
  return idx;
}

}  // namespace

DecimatedRows DecimateKeepingExtremes(const TrajectoryColumns& t, const std::vector<std::size_t>& columns,
                                      std::size_t max_points) {
  if (t.rows <= max_points) {
    DecimatedRows all;
    for (std::size_t i = 0; i < t.rows; ++i) all.idx.push_back(i);
    return all;
  }
  const auto fits = [&](std::size_t buckets) { return BucketExtremes(t, columns, buckets).size() <= max_points; };
  if (!fits(1))
    throw std::invalid_argument(fmt::format(
        "its first and last sample and the minimum and maximum of each of its {} plotted columns are {} samples",
        columns.size(), BucketExtremes(t, columns, 1).size()));
  // Bisection between a count that fits (lo) and one that cannot (hi: more buckets than max_points, each
  // keeping at least one row).
  std::size_t lo = 1, hi = max_points + 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (fits(mid) ? lo : hi) = mid;
  }
  return {BucketExtremes(t, columns, lo), lo};
}

std::string TrajectoryColumnsJson(const TrajectoryColumns& t, const std::vector<std::size_t>& shown,
                                  const std::vector<std::size_t>& idx) {
  std::string s = "{";
  bool first = true;
  for (std::size_t c : shown) {
    const std::vector<double>& col = t.cols[c];
    const bool time = t.names[c] == "t";
    auto num = [&](double v) { return !std::isfinite(v) ? std::string("null") : time ? fmt::format("{:.7g}", v) : fmt::format("{:.6g}", v); };
    s += fmt::format("{}{}:", first ? "" : ",", nlohmann::json(t.names[c]).dump());
    first = false;
    bool constant = !time;
    for (std::size_t i : idx) constant = constant && std::isfinite(col[i]) && col[i] == col[idx.front()];
    if (constant) {
      s += num(col[idx.front()]);
      continue;
    }
    s += '[';
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (k) s += ',';
      s += num(col[idx[k]]);
    }
    s += ']';
  }
  return s + "}";
}

}  // namespace tiltrotor
