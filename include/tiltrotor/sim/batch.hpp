// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Many independent runs advanced together, one command period per Step(), in parallel on a TBB
/// pool: the core of a vectorised environment (Python's VecEnv, docs/python.md). Each run is a
/// Simulation of its own vehicle, environment, wind and options, so a batch of one is Env.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

/// What one run of a batch flies.
struct BatchRun {
  VehicleParams vehicle;
  EnvironmentParams environment;
  WindParams wind;
  InitialConditions initial;
  SimulationOptions options;  ///< input_rate is the step rate; no samples are kept (keep_samples)
};

class SimulationBatch {
 public:
  /// Row-major (runs × channels) commands and (runs × 12) states, as numpy lays them out.
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// `size` runs, none started; `threads` 0: TBB's default (every core), 1: serial.
  explicit SimulationBatch(std::size_t size, int threads = 0);
  ~SimulationBatch();
  SimulationBatch(const SimulationBatch&) = delete;
  SimulationBatch& operator=(const SimulationBatch&) = delete;

  std::size_t size() const { return runs_.size(); }
  /// (Re)start run i at t = 0 (its model, wind field and simulation are built anew). Throws as
  /// Simulation does (ParameterError, std::invalid_argument), std::out_of_range for a bad i.
  void Start(std::size_t i, BatchRun run);
  /// For every run i with active[i] != 0 that is running: hold row i of `commands` (one value per
  /// channel) until its next command instant (min((k + 1)/input_rate, duration) after k steps); then
  /// every run's 12-state into row i of `states` (as States()). In parallel; a run's steps do not
  /// depend on the others or on the thread count. Throws std::invalid_argument if the shapes do not
  /// match (rows: size(); columns: the runs' channels, and 12).
  void Step(const Eigen::Ref<const Rows>& commands, const std::vector<std::uint8_t>& active, Eigen::Ref<Rows> states);
  /// Every run's 12-state now, one row each (zeros for a run not started).
  void States(Eigen::Ref<Rows> out) const;

  bool started(std::size_t i) const;
  double time(std::size_t i) const;       ///< [s]
  bool stopped(std::size_t i) const;      ///< ended early (a termination condition): Simulation::stopped()
  bool finished(std::size_t i) const;     ///< reached its duration
  SimStatus status(std::size_t i) const;  ///< valid once stopped()
  const std::string& reason(std::size_t i) const;
  const Simulation& simulation(std::size_t i) const;  ///< a started run's Simulation

 private:
  struct Slot;
  const Slot& At(std::size_t i) const;
  void CheckStates(const Eigen::Ref<Rows>& out) const;
  void CheckStarted(std::size_t i) const;  ///< std::out_of_range, or std::logic_error if not started
  std::vector<std::unique_ptr<Slot>> runs_;
  /// Record run i's time and flags in the contiguous arrays below (in the parallel step), so that
  /// reading them for a thousand runs touches no run's memory.
  void Note(std::size_t i, const Slot& s);
  std::vector<int> channels_;  ///< each run's actuator channels (0: not started), for the shape check
  std::vector<double> t_;
  std::vector<std::uint8_t> stopped_, finished_;
  int threads_;
  struct Pool;
  std::unique_ptr<Pool> pool_;  ///< the TBB arena (none for threads = 1)
};

}  // namespace tiltrotor
