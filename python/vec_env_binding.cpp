// SPDX-License-Identifier: GPL-3.0-or-later
// tiltrotor.VecEnv (docs/python.md "Many vehicles at once"): n vehicles of a scenario, or of a
// campaign's distributions (domain randomisation), stepped together in C++ (SimulationBatch, TBB)
// with numpy arrays in and out and nothing per vehicle in Python; Gymnasium's vector-environment
// conventions with next-step autoreset.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/sim/batch.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tiltrotor::python {
namespace {

using Rows = SimulationBatch::Rows;

/// Most vehicles of one VecEnv: 1e6 (each holds its model and a run, a few KB).
constexpr std::size_t kMaxVecEnvs = 1'000'000;

class VecEnv {
 public:
  /// `campaign`: the scenario (a campaign without parameters) or a loaded campaign file.
  /// `action`: "actuators" or "wrench" (ActionMap), allocated for the base scenario's nominal vehicle
  /// for every vehicle (a mixer designed for the vehicle as specified, flying the sampled ones).
  VecEnv(Campaign campaign, std::size_t n, int threads, const std::string& action)
      : c_(std::move(campaign)),
        actions_(c_.base.Nominal(), c_.base.environment, action),
        batch_(n, threads),
        episodes_(n, 0),
        pending_(n, 1) {
    if (n == 0 || n > kMaxVecEnvs)
      throw py::value_error(fmt::format("VecEnv: num_envs must be in [1, {}], got {}", kMaxVecEnvs, n));
    if (actions_.wrench()) commands_.resize(static_cast<Eigen::Index>(n), actions_.layout().size());
    parameters_.resize(n);
    references_.resize(n);
  }

  /// Every vehicle starts its next episode: episode k of vehicle i is campaign run i + n k, seeded
  /// by it (parameters, turbulence). `seed` replaces the campaign's master seed and restarts the count.
  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed) {
      c_.seed = *seed;
      std::fill(episodes_.begin(), episodes_.end(), 0);
    }
    for (std::size_t i = 0; i < size(); ++i) StartNext(i);
    return py::make_tuple(Observations(), Info(std::vector<std::uint8_t>(size(), 1)));
  }

  /// One command period for every vehicle: actions (n × channels). A vehicle whose episode ended at
  /// the previous step starts its next one instead (its action is ignored; obs is the new initial
  /// state, reward 0, neither flag set: next-step autoreset).
  py::tuple Step(const Eigen::Ref<const Rows>& actions) {
    if (static_cast<std::size_t>(actions.rows()) != size() || actions.cols() != actions_.size())
      throw py::value_error(fmt::format("VecEnv.step: actions must be ({}, {}) [{}], got ({}, {})", size(),
                                        actions_.size(), fmt::join(actions_.names(), ", "), actions.rows(),
                                        actions.cols()));
    const std::vector<std::uint8_t> restart = pending_;
    for (std::size_t i = 0; i < size(); ++i)
      if (restart[i]) StartNext(i);
    std::vector<std::uint8_t> active(size());
    for (std::size_t i = 0; i < size(); ++i) active[i] = !restart[i];
    py::array_t<double> obs({static_cast<py::ssize_t>(size()), py::ssize_t{12}});
    Eigen::Map<Rows> states(obs.mutable_data(), static_cast<Eigen::Index>(size()), 12);
    {
      py::gil_scoped_release release;
      if (actions_.wrench()) {
        for (Eigen::Index i = 0; i < actions.rows(); ++i)
          commands_.row(i) = actions_.Command(actions.row(i).transpose(), "VecEnv.step").transpose();
        batch_.Step(commands_, active, states);
      } else {
        batch_.Step(actions, active, states);
      }
    }
    py::array_t<double> reward(static_cast<py::ssize_t>(size()));
    py::array_t<bool> terminated(static_cast<py::ssize_t>(size())), truncated(static_cast<py::ssize_t>(size()));
    auto r = reward.mutable_unchecked<1>();
    auto te = terminated.mutable_unchecked<1>();
    auto tr = truncated.mutable_unchecked<1>();
    for (std::size_t i = 0; i < size(); ++i) {
      const auto k = static_cast<py::ssize_t>(i);
      if (restart[i]) {
        r(k) = 0;
        te(k) = tr(k) = false;
        continue;
      }
      te(k) = batch_.stopped(i);
      tr(k) = batch_.finished(i);
      pending_[i] = te(k) || tr(k);
      r(k) = references_[i] ? Reward(i, states.row(static_cast<Eigen::Index>(i)).head<3>().transpose()) : 0.0;
    }
    return py::make_tuple(obs, reward, terminated, truncated, Info(restart));
  }

  std::size_t size() const { return batch_.size(); }
  const ActionMap& actions() const { return actions_; }
  double dt() const { return 1.0 / c_.base.options.input_rate; }
  const Campaign& campaign() const { return c_; }
  /// The sampled parameters of vehicle i's episode, {path: value} (empty without a campaign).
  py::dict Parameters(std::size_t i) const {
    Check(i);
    py::dict d;
    if (!batch_.started(i)) return d;
    for (std::size_t k = 0; k < c_.parameters.size(); ++k) d[py::str(c_.parameters[k].path)] = parameters_[i][k];
    return d;
  }
  std::string Status(std::size_t i) const {
    Check(i);
    if (!batch_.started(i)) return "not started";
    return batch_.stopped(i) ? ToString(batch_.status(i)) : batch_.finished(i) ? "completed" : "running";
  }
  std::string Reason(std::size_t i) const {
    Check(i);
    if (!batch_.started(i)) return "";
    return batch_.stopped(i) ? batch_.reason(i) : std::string();
  }

 private:
  void Check(std::size_t i) const {
    if (i >= size()) throw py::index_error(fmt::format("VecEnv: vehicle {} of {}", i, size()));
  }
  void StartNext(std::size_t i) {
    const long index = static_cast<long>(i + size() * episodes_[i]);
    ++episodes_[i];
    const std::vector<double> values = SampleParameters(c_, index);
    parameters_[i] = values;
    Scenario s = MakeRunScenario(c_, values, RunSeed(c_.seed, index));
    references_[i] = s.control ? s.control->reference : nullptr;
    batch_.Start(i, {std::move(s.vehicle), s.environment, std::move(s.wind), s.initial, s.options});
    pending_[i] = 0;
  }
  /// −‖p − p_ref(t)‖ [m] with the scenario's reference (a closed-loop scenario's): as Env.
  double Reward(std::size_t i, const Eigen::Vector3d& p_N) const {
    return -(p_N - references_[i]->At(batch_.time(i)).p_N).norm();
  }
  py::array_t<double> Observations() const {
    py::array_t<double> obs({static_cast<py::ssize_t>(size()), py::ssize_t{12}});
    Eigen::Map<Rows> out(obs.mutable_data(), static_cast<Eigen::Index>(size()), 12);
    batch_.States(out);
    return obs;
  }
  py::dict Info(const std::vector<std::uint8_t>& restarted) const {
    py::array_t<double> t(static_cast<py::ssize_t>(size()));
    py::array_t<long> episode(static_cast<py::ssize_t>(size()));
    py::array_t<bool> reset(static_cast<py::ssize_t>(size()));
    auto tt = t.mutable_unchecked<1>();
    auto ep = episode.mutable_unchecked<1>();
    auto rs = reset.mutable_unchecked<1>();
    for (std::size_t i = 0; i < size(); ++i) {
      const auto k = static_cast<py::ssize_t>(i);
      tt(k) = batch_.started(i) ? batch_.time(i) : 0.0;
      ep(k) = episodes_[i] - 1;
      rs(k) = restarted[i] != 0;
    }
    py::dict d;
    d["t"] = t;
    d["episode"] = episode;
    d["reset"] = reset;
    return d;
  }

  Campaign c_;
  ActionMap actions_;
  SimulationBatch batch_;
  Rows commands_;  ///< a wrench action's allocated commands (n × channels)
  std::vector<long> episodes_;             ///< episodes started per vehicle
  std::vector<std::uint8_t> pending_;      ///< the episode ended: the next step restarts it
  std::vector<std::vector<double>> parameters_;
  std::vector<std::shared_ptr<const Reference>> references_;
};

std::unique_ptr<VecEnv> MakeVecEnv(const py::object& source, std::size_t n, std::optional<std::uint64_t> seed,
                                   int threads, const std::string& action) {
  Campaign c;
  if (py::isinstance<Scenario>(source)) {
    c.base = source.cast<Scenario>();
    c.name = c.base.name;
  } else {
    c = LoadCampaign(PathString(source));
    CheckScenario(c.base);
  }
  if (seed) c.seed = *seed;
  c.base.options.Validate();
  if (threads < 0) throw py::value_error(fmt::format("VecEnv: threads must be >= 0 (0: every core), got {}", threads));
  return std::make_unique<VecEnv>(std::move(c), n, threads, action);
}

}  // namespace

void BindVecEnv(py::module_& m) {
  py::class_<VecEnv>(m, "VecEnv", R"doc(n vehicles stepped together in C++, with numpy arrays in and out (docs/python.md).

venv = VecEnv(source, num_envs, seed=None, threads=0)
obs, info = venv.reset(seed=None)                                  # obs (n, 12); first, as in Gymnasium
obs, reward, terminated, truncated, info = venv.step(actions)      # actions (n, channels)

source: a Scenario (every vehicle flies it, each with its own turbulence and sensor seeds) or a
campaign file (each episode's vehicle, wind and controller-model parameters drawn from its
distributions: domain randomisation). Episode k of vehicle i is the campaign's run i + n k, so a
seed gives the same episodes whatever the thread count. Gymnasium's vector conventions with
next-step autoreset: a vehicle whose episode ended (terminated: stopped early, truncated: reached
the duration) starts its next episode at the following step(), which ignores its action and
returns its initial state, reward 0 and info['reset'] True. action='wrench' takes rows [Fx, Fz, Mx,
My, Mz] (N, N m) through the base vehicle's control allocation, as Env. reward is -|p - p_ref(t)| [m] for a
closed-loop scenario's reference, else 0 (as Env). info: t, episode, reset (arrays).)doc")
      .def(py::init(&MakeVecEnv), "source"_a, "num_envs"_a, "seed"_a = py::none(), "threads"_a = 0,
           "action"_a = "actuators")
      .def("reset", &VecEnv::Reset, "seed"_a = py::none(),
           "Every vehicle starts a new episode; seed replaces the master seed and restarts the episode count.")
      .def("step", &VecEnv::Step, "actions"_a, "One command period for every vehicle (float64, C order: no copy).")
      .def("parameters", &VecEnv::Parameters, "i"_a, "The sampled campaign parameters of vehicle i's episode.")
      .def("status", &VecEnv::Status, "i"_a, "'running', 'completed' or how vehicle i's episode stopped.")
      .def("reason", &VecEnv::Reason, "i"_a, "Why vehicle i's episode stopped ('' if it did not).")
      .def_property_readonly("num_envs", &VecEnv::size)
      .def_property_readonly("dt", &VecEnv::dt, "the command period 1/input_rate [s]")
      .def_property_readonly("action_names", [](const VecEnv& e) { return e.actions().names(); },
                             "one vehicle's action values, as Env.action_names (rad/s, rad; or N, N m body FRD)")
      .def_property_readonly("single_action_space", [](const VecEnv& e) { return e.actions().Space(); },
                             "one vehicle's action space, as Env.action_space")
      .def_property_readonly("single_observation_space", [](const VecEnv&) { return ObservationBox(); },
                             "one vehicle's observation space: the unbounded 12-state (SI, rad)")
      .def("__len__", &VecEnv::size)
      .def("__repr__", [](const VecEnv& e) {
        return fmt::format("<tiltrotor.VecEnv '{}', {} vehicles, {} parameters>", e.campaign().name, e.size(),
                           e.campaign().parameters.size());
      });
}

}  // namespace tiltrotor::python
