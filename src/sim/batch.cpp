// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/sim/batch.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <stdexcept>

namespace tiltrotor {
namespace {
/// Runs per parallel task, and the fewest runs that are stepped in parallel.
constexpr std::size_t kParallelGrain = 16;
}  // namespace

struct SimulationBatch::Pool {
  explicit Pool(int threads) : arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
  tbb::task_arena arena;
};

struct SimulationBatch::Slot {
  BatchRun run;
  std::unique_ptr<Model<double>> model;
  std::unique_ptr<WindField> wind;
  std::unique_ptr<Simulation> sim;
  long steps = 0;
  /// The end of the last command period [s]: the run reached its duration when it holds here.
  double End() const { return run.options.duration; }
};

SimulationBatch::SimulationBatch(std::size_t size, int threads) : threads_(threads) {
  if (threads < 0) throw std::invalid_argument(fmt::format("SimulationBatch: threads = {} must be >= 0", threads));
  if (threads != 1) pool_ = std::make_unique<Pool>(threads);
  runs_.reserve(size);
  for (std::size_t i = 0; i < size; ++i) runs_.push_back(std::make_unique<Slot>());
  channels_.assign(size, 0);
  t_.assign(size, 0.0);
  stopped_.assign(size, 0);
  finished_.assign(size, 0);
}
SimulationBatch::~SimulationBatch() = default;

const SimulationBatch::Slot& SimulationBatch::At(std::size_t i) const {
  if (i >= runs_.size()) throw std::out_of_range(fmt::format("SimulationBatch: run {} of {}", i, runs_.size()));
  return *runs_[i];
}

void SimulationBatch::Start(std::size_t i, BatchRun run) {
  (void)At(i);
  // A batch steps, it does not log: a thousand runs do not keep a thousand trajectories (about
  // 3 KB a sample); the steps stay those of the logged run (keep_samples).
  run.options.keep_samples = false;
  run.options.progress = nullptr;
  auto slot = std::make_unique<Slot>();
  slot->run = std::move(run);
  slot->model = std::make_unique<Model<double>>(slot->run.vehicle, slot->run.environment);
  slot->wind = std::make_unique<WindField>(slot->run.wind, slot->run.options.duration);
  slot->sim = std::make_unique<Simulation>(*slot->model, *slot->wind, slot->run.options, slot->run.initial);
  channels_[i] = slot->model->num_inputs();
  Note(i, *slot);
  runs_[i] = std::move(slot);
}

void SimulationBatch::Note(std::size_t i, const Slot& s) {
  t_[i] = s.sim->time();
  stopped_[i] = s.sim->stopped();
  finished_[i] = !stopped_[i] && t_[i] >= s.End() - 1e-12;
}

void SimulationBatch::Step(const Eigen::Ref<const Rows>& commands, const std::vector<std::uint8_t>& active,
                           Eigen::Ref<Rows> states) {
  const std::size_t n = runs_.size();
  if (static_cast<std::size_t>(commands.rows()) != n || active.size() != n)
    throw std::invalid_argument(fmt::format("SimulationBatch::Step: {} command rows and {} active flags for {} runs",
                                            commands.rows(), active.size(), n));
  CheckStates(states);
  for (std::size_t i = 0; i < n; ++i)  // contiguous: no run's memory is touched here
    if (active[i] && channels_[i] > 0 && channels_[i] != commands.cols())
      throw std::invalid_argument(fmt::format("SimulationBatch::Step: run {} has {} actuator channels, the commands {}",
                                              i, channels_[i], commands.cols()));
  const auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    InputVector<double> u(commands.cols());
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      Slot& s = *runs_[i];
      const auto row = static_cast<Eigen::Index>(i);
      if (!s.sim) {
        states.row(row).setZero();
        continue;
      }
      if (active[i] && !stopped_[i] && !finished_[i]) {  // the flags of the last Note
        u = commands.row(row).transpose();
        const double t_end = std::min(static_cast<double>(s.steps + 1) / s.run.options.input_rate, s.End());
        s.sim->Hold(u, t_end);
        ++s.steps;
      }
      states.row(row) = s.sim->EulerState().transpose();
      Note(i, s);
    }
  };
  // A few runs are not worth the pool (a parallel_for costs a few µs; one run's step about 1 µs).
  if (threads_ == 1 || n < kParallelGrain) {
    body(tbb::blocked_range<std::size_t>(0, n));
    return;
  }
  pool_->arena.execute([&] { tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kParallelGrain), body); });
}

void SimulationBatch::CheckStates(const Eigen::Ref<Rows>& out) const {
  if (static_cast<std::size_t>(out.rows()) != runs_.size() || out.cols() != 12)
    throw std::invalid_argument(fmt::format("SimulationBatch: a {}×{} state output for {} runs × 12 states",
                                            out.rows(), out.cols(), runs_.size()));
}

void SimulationBatch::States(Eigen::Ref<Rows> out) const {
  CheckStates(out);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    if (runs_[i]->sim) out.row(row) = runs_[i]->sim->EulerState().transpose();
    else out.row(row).setZero();
  }
}

bool SimulationBatch::started(std::size_t i) const {
  (void)At(i);
  return channels_[i] != 0;
}
const Simulation& SimulationBatch::simulation(std::size_t i) const {
  CheckStarted(i);
  return *runs_[i]->sim;
}
void SimulationBatch::CheckStarted(std::size_t i) const {
  if (i >= runs_.size()) throw std::out_of_range(fmt::format("SimulationBatch: run {} of {}", i, runs_.size()));
  if (channels_[i] == 0) throw std::logic_error(fmt::format("SimulationBatch: run {} was not started", i));
}
double SimulationBatch::time(std::size_t i) const {
  CheckStarted(i);
  return t_[i];
}
bool SimulationBatch::stopped(std::size_t i) const {
  CheckStarted(i);
  return stopped_[i] != 0;
}
bool SimulationBatch::finished(std::size_t i) const {
  CheckStarted(i);
  return finished_[i] != 0;
}
SimStatus SimulationBatch::status(std::size_t i) const { return simulation(i).status(); }
const std::string& SimulationBatch::reason(std::size_t i) const { return simulation(i).reason(); }

}  // namespace tiltrotor
