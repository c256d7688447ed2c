// SPDX-License-Identifier: GPL-3.0-or-later
// Campaigns (study/campaign.hpp): the parameter-path and metric tables, seeds and sampling, the
// runner on a TBB pool, a record's exact encoding, and the aggregate statistics.
#include "tiltrotor/study/campaign.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// How a parameter path changes a scenario: `apply(run, base, value)`.
struct ParameterPath {
  ParameterPathInfo info;
  std::function<void(Scenario&, const Scenario&, double)> apply;
};

void ShiftCom(Scenario& s, const Scenario& base, int axis, double d) {
  // The CoM moves by d along body axis `axis`: every point's position relative to the CoM moves by −d.
  // (Applied relative to the base, so x, y and z offsets compose.)
  for (int i = 0; i < 3; ++i) {
    s.vehicle.rotors[i].position_B[axis] = base.vehicle.rotors[i].position_B[axis] - d;
  }
  s.vehicle.aero.center_of_pressure_B[axis] = base.vehicle.aero.center_of_pressure_B[axis] - d;
  if (s.vehicle.wing && base.vehicle.wing)
    s.vehicle.wing->r_ac_B[axis] = base.vehicle.wing->r_ac_B[axis] - d;
}

/// Rotor i's thrust (resp. torque) law = the base's × v: k_T, or every C_T of a propeller.
void ScaleRotorLaw(Scenario& s, const Scenario& base, double v, bool thrust) {
  for (int i = 0; i < 3; ++i) {
    RotorParams& r = s.vehicle.rotors[i];
    const RotorParams& b = base.vehicle.rotors[i];
    (thrust ? r.k_T : r.k_Q) = thrust ? b.k_T : b.k_Q;
    if (r.propeller && b.propeller) (thrust ? r.propeller->C_T : r.propeller->C_Q) = thrust ? b.propeller->C_T : b.propeller->C_Q;
    thrust ? r.ScaleThrust(v) : r.ScaleTorque(v);
  }
}

const std::vector<ParameterPath>& Paths() {
  static const std::vector<ParameterPath> paths = [] {
    std::vector<ParameterPath> p;
    const auto add = [&](std::string_view path, std::string_view desc, bool positive, bool closed,
                         std::function<void(Scenario&, const Scenario&, double)> f) {
      p.push_back({{path, desc, positive, closed}, std::move(f)});
    };
    add("duration_s", "the run's duration [s] (replaces the base value)", true, false,
        [](Scenario& s, const Scenario&, double v) { s.options.duration = v; });
    add("vehicle.mass_kg", "plant mass [kg] (replaces the base value)", true,
        false, [](Scenario& s, const Scenario&, double v) { s.vehicle.mass = v; });
    add("vehicle.mass_scale", "plant mass = base mass x value", true, false,
        [](Scenario& s, const Scenario& b, double v) { s.vehicle.mass = b.vehicle.mass * v; });
    add("vehicle.inertia_scale", "plant inertia matrix = base inertia x value", true, false,
        [](Scenario& s, const Scenario& b, double v) { s.vehicle.inertia = b.vehicle.inertia * v; });
    add("vehicle.kT_scale", "every rotor's thrust law = base x value (k_T, or a propeller's C_T(J))", true, false,
        [](Scenario& s, const Scenario& b, double v) { ScaleRotorLaw(s, b, v, true); });
    add("vehicle.kQ_scale", "every rotor's drag-torque law = base x value (k_Q, or a propeller's C_Q(J))", true, false,
        [](Scenario& s, const Scenario& b, double v) { ScaleRotorLaw(s, b, v, false); });
    static const std::string rotor_paths[3] = {"vehicle.rotors.left.kT_scale", "vehicle.rotors.right.kT_scale",
                                               "vehicle.rotors.back.kT_scale"};
    for (int i = 0; i < 3; ++i)
      add(rotor_paths[i], "this rotor's thrust law x value (after vehicle.kT_scale)", true, false,
          [i](Scenario& s, const Scenario&, double v) { s.vehicle.rotors[i].ScaleThrust(v); });
    static const std::string com_paths[3] = {"vehicle.com_offset_m.x", "vehicle.com_offset_m.y",
                                             "vehicle.com_offset_m.z"};
    for (int a = 0; a < 3; ++a)
      add(com_paths[a], "CoM displacement along this body axis [m]: rotor positions, the centre of pressure and the wing's r_ac move by -value",
          false, false, [a](Scenario& s, const Scenario& b, double v) { ShiftCom(s, b, a, v); });
    static const std::string wind_paths[3] = {"wind.constant_m_s.x", "wind.constant_m_s.y", "wind.constant_m_s.z"};
    for (int a = 0; a < 3; ++a)
      add(wind_paths[a], "mean wind, this NED component [m/s] (replaces the base value)", false, false,
          [a](Scenario& s, const Scenario&, double v) { s.wind.constant_N[a] = v; });
    add("wind.turbulence.sigma_scale",
        "the base's turbulence RMS intensities x value (its scale lengths kept; W20 scales alike)", true, false,
        [](Scenario& s, const Scenario& b, double v) {
          // LoadCampaign rejects a base without turbulence at the parameter's line; a campaign built
          // otherwise gets this run's error.
          if (!b.wind.turbulence) throw ParameterError("wind.turbulence.sigma_scale", "the base scenario has no turbulence");
          s.wind.turbulence->sigma = b.wind.turbulence->sigma * v;
        });
    add("wind.turbulence.seed",
        "the turbulence's seed, an integer >= 0 (replaces the run's own, SubSeed(run seed, path)): a grid of "
        "seeds flies the same turbulences at each value of the other parameters",
        false, false, [](Scenario& s, const Scenario&, double v) {
          if (!s.wind.turbulence) throw ParameterError("wind.turbulence.seed", "the base scenario has no turbulence");
          s.wind.turbulence->seed = static_cast<std::uint64_t>(v);
        });
    struct State {
      const char* path;
      int index;
      double to_si;
      const char* desc;
    };
    static const State states[] = {
        {"initial_state.x", 0, 1, "initial north position [m]"},
        {"initial_state.y", 1, 1, "initial east position [m]"},
        {"initial_state.z", 2, 1, "initial down position [m]"},
        {"initial_state.u", 3, 1, "initial body velocity u [m/s]"},
        {"initial_state.v", 4, 1, "initial body velocity v [m/s]"},
        {"initial_state.w", 5, 1, "initial body velocity w [m/s]"},
        {"initial_state.phi_deg", 6, kDegToRad, "initial roll [deg]"},
        {"initial_state.theta_deg", 7, kDegToRad, "initial pitch [deg]"},
        {"initial_state.psi_deg", 8, kDegToRad, "initial yaw [deg]"},
        {"initial_state.p_deg_s", 9, kDegToRad, "initial roll rate [deg/s]"},
        {"initial_state.q_deg_s", 10, kDegToRad, "initial pitch rate [deg/s]"},
        {"initial_state.r_deg_s", 11, kDegToRad, "initial yaw rate [deg/s]"},
    };
    for (const State& st : states)
      add(st.path, st.desc, false, false,
          [st](Scenario& s, const Scenario&, double v) { s.initial.x0[st.index] = v * st.to_si; });
    add("control.model_mismatch.mass_scale", "controller's model mass = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.mass_scale = v; });
    add("control.model_mismatch.inertia_scale", "controller's model inertia = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.inertia_scale = v; });
    add("control.model_mismatch.thrust_coefficient_scale", "controller's model thrust law (k_T or C_T(J)) = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.thrust_coefficient_scale = v; });
    add("control.model_mismatch.lift_coefficient_scale",
        "controller's model wing lift law (C_L0, C_Lalpha, C_Lq, C_Leta) = nominal x value (a winged vehicle)", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.lift_coefficient_scale = v; });
    return p;
  }();
  return paths;
}

/// The campaign metrics: the run's own two, `stable`, then every FlightMetrics number
/// (FlightMetricFields), then a mission's (MissionSummaryFields; NaN without a mission reference).
const std::vector<MetricInfo>& Metrics() {
  static const std::vector<MetricInfo> metrics = [] {
    std::vector<MetricInfo> m{{"t_final_s", false, false, "time the run ended [s]"},
                              {"final_distance_m", false, false, "distance between the initial and the final position [m]"},
                              {"stable", true, true, "FlightMetrics::stable (1/0)"}};
    for (const FlightMetricField& f : FlightMetricFields()) m.push_back({f.name, true, false, f.description});
    for (const MissionSummaryField& f : MissionSummaryFields()) m.push_back({f.name, true, false, f.description});
    return m;
  }();
  return metrics;
}

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// The uniform double in [0, 1) of a 64-bit word (53 bits).
double Unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

/// A SplitMix64 stream.
struct Stream {
  std::uint64_t state;
  std::uint64_t Next() {
    state += 0x9E3779B97F4A7C15ULL;
    return SplitMix64(state);
  }
};

double Draw(const Distribution& d, std::uint64_t seed) {
  Stream s{seed};
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return d.a;
    case Distribution::Kind::kUniform:
      return d.a + (d.b - d.a) * Unit(s.Next());
    case Distribution::Kind::kLogUniform:
      return std::exp(std::log(d.a) + (std::log(d.b) - std::log(d.a)) * Unit(s.Next()));
    case Distribution::Kind::kNormal: {
      if (d.b == 0) return d.a;
      // Inverse CDF on the (truncated) probability interval: one draw, no rejection loop.
      const double pl = d.low ? Phi((*d.low - d.a) / d.b) : 0.0, ph = d.high ? Phi((*d.high - d.a) / d.b) : 1.0;
      double u = pl + (ph - pl) * ((static_cast<double>(s.Next() >> 11) + 0.5) * 0x1.0p-53);
      u = std::clamp(u, 1e-300, 1.0 - 1e-16);
      double x = d.a - d.b * std::sqrt(2.0) * boost::math::erfc_inv(2.0 * u);
      if (d.low) x = std::max(x, *d.low);
      if (d.high) x = std::min(x, *d.high);
      return x;
    }
    case Distribution::Kind::kChoice: {
      const auto n = d.values.size();
      return d.values[std::min<std::size_t>(n - 1, static_cast<std::size_t>(Unit(s.Next()) * static_cast<double>(n)))];
    }
    case Distribution::Kind::kGrid:
      break;  // by run index (SampleParameters)
  }
  return d.a;
}

double MetricValue(const std::string& name, const Scenario& s, const ScenarioResult& r) {
  const SimulationResult& sim = r.simulation;
  if (name == "t_final_s") return sim.t_final;
  if (name == "final_distance_m") return (sim.final_state.head<3>() - s.initial.x0.head<3>()).norm();
  if (!r.closed_loop) return kNaN;
  const FlightMetrics& m = r.closed_loop->metrics;
  if (name == "stable") return m.stable ? 1.0 : 0.0;
  if (const FlightMetricField* f = FindFlightMetric(name)) return m.*(f->member);
  if (const MissionSummaryField* f = FindMissionSummaryField(name))
    return r.closed_loop->mission ? f->value(*r.closed_loop->mission) : kNaN;
  throw std::logic_error("unknown metric " + name);
}

bool Passes(const Campaign& c, const RunRecord& r) {
  if (r.status != ToString(SimStatus::kCompleted)) return false;
  for (const PassCriterion& p : c.pass) {
    const auto it = std::find(c.metrics.begin(), c.metrics.end(), p.metric);
    const double v = r.metrics[static_cast<std::size_t>(it - c.metrics.begin())];
    if (p.equals && (v != 0) != *p.equals) return false;
    if (p.min && !(v >= *p.min)) return false;  // NaN fails
    if (p.max && !(v <= *p.max)) return false;
  }
  return true;
}

/// Linear-interpolation percentile (type 7) of sorted values.
double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

/// The controller-option family's row.
constexpr ParameterPathInfo kControllerOptionInfo{
    "control.controller.options.KEY", "the numeric controller option KEY (as in the controller file)", false, true};

/// The mission-leg family's row.
constexpr ParameterPathInfo kMissionLegInfo{
    "control.reference.legs[N].KEY", "the numeric key KEY of leg N (from 0) of the base scenario's mission", false, true};

/// The wing-number family's row.
constexpr ParameterPathInfo kWingNumberInfo{
    "vehicle.wing.KEY",
    "the plant's wing number KEY in its unit, as in vehicle files (C_m_alpha_per_rad, stall_angle_deg, ...; "
    "replaces the base value; the controller keeps the base wing)",
    false, false};

std::span<const ParameterPathInfo> CampaignParameterPaths() {
  static const std::vector<ParameterPathInfo> infos = [] {
    std::vector<ParameterPathInfo> v;
    for (const ParameterPath& p : Paths()) v.push_back(p.info);
    v.push_back(kControllerOptionInfo);
    v.push_back(kMissionLegInfo);
    v.push_back(kWingNumberInfo);
    return v;
  }();
  return infos;
}

std::string_view ControllerOptionKey(std::string_view path) {
  return path.starts_with(kControllerOptionPath) ? path.substr(kControllerOptionPath.size()) : std::string_view{};
}

std::string_view WingNumberKey(std::string_view path) {
  return path.starts_with(kWingNumberPath) ? path.substr(kWingNumberPath.size()) : std::string_view{};
}

void SetWingNumber(VehicleParams& vehicle, std::string_view key, double value) {
  if (!vehicle.wing)
    throw std::invalid_argument(fmt::format("vehicle.wing.{} needs a vehicle with a wing ('{}' has none)", key, vehicle.name));
  const WingNumber* n = FindWingNumber(key);
  if (!n) throw std::invalid_argument(fmt::format("the wing has no number '{}'", key));
  if ((n->sign == WingNumber::Sign::kPositive && !(value > 0)) ||
      (n->sign == WingNumber::Sign::kNonNegative && !(value >= 0)))
    throw ParameterError(WingField(key), fmt::format("value {} is out of range: expected {}", value, n->expected));
  (*vehicle.wing).*(n->field) = value * n->to_si;
  vehicle.wing->Validate("wing.");
}

std::optional<MissionLegPath> ParseMissionLegPath(std::string_view path) {
  if (!path.starts_with(kMissionLegPath)) return std::nullopt;
  std::string_view rest = path.substr(kMissionLegPath.size());
  const std::size_t close = rest.find("].");
  if (close == 0 || close == std::string_view::npos || close > 6) return std::nullopt;  // at most 999 999
  MissionLegPath p;
  for (const char c : rest.substr(0, close)) {
    if (c < '0' || c > '9') return std::nullopt;
    p.leg = p.leg * 10 + static_cast<std::size_t>(c - '0');
  }
  p.key = rest.substr(close + 2);
  if (p.key.empty()) return std::nullopt;
  return p;
}

std::shared_ptr<const MissionReference> MissionWithLegValues(
    const MissionReference& mission, std::span<const std::pair<MissionLegPath, double>> values) {
  std::vector<MissionLeg> legs = mission.legs();
  for (const auto& [path, value] : values) {
    if (path.leg >= legs.size())
      throw std::invalid_argument(
          fmt::format("the mission has no leg {}: it has {} (legs[0] to legs[{}])", path.leg, legs.size(), legs.size() - 1));
    MissionLeg& leg = legs[path.leg];
    const auto numbers = MissionLegNumbers(leg.type);
    const auto it = std::find_if(numbers.begin(), numbers.end(), [&](const MissionLegNumber& n) { return n.key == path.key; });
    if (it == numbers.end())
      throw std::invalid_argument(fmt::format("leg {} is a {} leg, which has no numeric key '{}'", path.leg,
                                              ToString(leg.type), path.key));
    it->set(leg, value * it->to_si);
  }
  return std::make_shared<MissionReference>(mission.start(), std::move(legs));
}

std::span<const MetricInfo> CampaignMetrics() { return Metrics(); }

std::uint64_t Fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t RunSeed(std::uint64_t master, long index) {
  return SplitMix64(master + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1));
}

std::uint64_t SubSeed(std::uint64_t run_seed, std::string_view name) { return SplitMix64(run_seed ^ Fnv1a(name)); }

const ParameterPathInfo* FindCampaignParameterPath(std::string_view path) {
  for (const ParameterPath& p : Paths())
    if (p.info.path == path) return &p.info;
  if (!ControllerOptionKey(path).empty()) return &kControllerOptionInfo;
  if (!WingNumberKey(path).empty()) return &kWingNumberInfo;
  return ParseMissionLegPath(path) ? &kMissionLegInfo : nullptr;
}

const MetricInfo* FindCampaignMetric(std::string_view name) {
  for (const MetricInfo& m : Metrics())
    if (m.name == name) return &m;
  return nullptr;
}

double NormalMass(const Distribution& d) {
  const double pl = d.low ? Phi((*d.low - d.a) / d.b) : 0.0, ph = d.high ? Phi((*d.high - d.a) / d.b) : 1.0;
  return ph - pl;
}

std::vector<double> SampleParameters(const Campaign& c, long index) {
  const std::uint64_t seed = RunSeed(c.seed, index);
  std::vector<double> out(c.parameters.size());
  // Grids: mixed-radix digits of the run index, the last grid parameter varying fastest.
  std::uint64_t rest = static_cast<std::uint64_t>(index);
  for (std::size_t k = c.parameters.size(); k-- > 0;) {
    const Distribution& d = c.parameters[k].distribution;
    if (d.kind != Distribution::Kind::kGrid) continue;
    out[k] = d.values[rest % d.values.size()];
    rest /= d.values.size();
  }
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    if (c.parameters[k].distribution.kind != Distribution::Kind::kGrid)
      out[k] = Draw(c.parameters[k].distribution, SubSeed(seed, c.parameters[k].path));
  return out;
}

Scenario MakeRunScenario(const Campaign& c, const std::vector<double>& values, std::uint64_t run_seed) {
  Scenario s = c.base;
  // The run's own seeds first, so that a `wind.turbulence.seed` parameter replaces them.
  if (s.wind.turbulence) s.wind.turbulence->seed = SubSeed(run_seed, "wind.turbulence.seed");
  if (s.control) s.control->sensor.seed = SubSeed(run_seed, "control.sensor.seed");
  // The perturbations change the plant, not what was designed for it: the controller's model and
  // the open-loop trims stay those of the base scenario.
  if (!s.nominal_vehicle) s.nominal_vehicle = c.base.vehicle;
  if (!s.control) s.inputs = ResolvedInputs(c.base);
  // In the table's order, not the file's, so that e.g. a rotor's kT_scale applies after vehicle.kT_scale.
  for (const ParameterPath& p : Paths())
    for (std::size_t k = 0; k < c.parameters.size(); ++k)
      if (c.parameters[k].path == p.info.path) p.apply(s, c.base, values[k]);
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    if (const std::string_view key = WingNumberKey(c.parameters[k].path); !key.empty())
      SetWingNumber(s.vehicle, key, values[k]);
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    if (const std::string_view key = ControllerOptionKey(c.parameters[k].path); !key.empty())
      s.control->controller.options.Set(std::string(key), values[k]);
  std::vector<std::pair<MissionLegPath, double>> legs;
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    if (const auto leg = ParseMissionLegPath(c.parameters[k].path)) legs.emplace_back(*leg, values[k]);
  if (!legs.empty()) {
    const auto* mission = s.control ? dynamic_cast<const MissionReference*>(s.control->reference.get()) : nullptr;
    if (!mission) throw std::invalid_argument("control.reference.legs[N].KEY needs a base scenario with a mission reference");
    s.control->reference = MissionWithLegValues(*mission, legs);
  }
  return s;
}

RunRecord RunCampaignIndex(const Campaign& c, long index, ScenarioResult* result) {
  RunRecord r;
  r.run = index;
  r.seed = RunSeed(c.seed, index);
  r.parameters = SampleParameters(c, index);
  r.metrics.assign(c.metrics.size(), kNaN);
  try {
    const Scenario s = MakeRunScenario(c, r.parameters, r.seed);
    ScenarioResult res = RunScenario(s);
    r.status = ToString(res.simulation.status);
    r.reason = res.simulation.reason;
    for (std::size_t k = 0; k < c.metrics.size(); ++k) r.metrics[k] = MetricValue(c.metrics[k], s, res);
    if (result) *result = std::move(res);
  } catch (const std::exception& e) {
    r.status = "error";
    r.reason = e.what();
  }
  r.pass = Passes(c, r);
  return r;
}

std::vector<RunRecord> RunCampaignIndices(const Campaign& c, const std::vector<long>& indices, int threads,
                                          const std::function<void(const RunRecord&)>& on_done) {
  std::vector<RunRecord> out(indices.size());
  std::mutex mutex;
  const auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      out[i] = RunCampaignIndex(c, indices[i]);
      if (on_done) {
        const std::lock_guard<std::mutex> lock(mutex);
        on_done(out[i]);
      }
    }
  };
  // One task per run (grain 1, simple partitioner): runs differ in length, TBB's work stealing balances.
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, indices.size(), 1), body, tbb::simple_partitioner());
  });
  return out;
}

// ---- a record's exact encoding ------------------------------------------------------------------

namespace {

void PutWord(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void PutBytes(std::string& s, const std::string& text) {
  PutWord(s, text.size());
  s += text;
}

void PutDoubles(std::string& s, const std::vector<double>& v) {
  PutWord(s, v.size());
  for (const double x : v) PutWord(s, std::bit_cast<std::uint64_t>(x));
}

/// Reads EncodeRunRecord's fields in order; throws std::invalid_argument past the end.
class RecordReader {
 public:
  explicit RecordReader(std::string_view bytes) : rest_(bytes) {}
  std::uint64_t Word() {
    Need(1, 8, "a number");
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<unsigned char>(rest_[static_cast<std::size_t>(i)])} << (8 * i);
    rest_.remove_prefix(8);
    return v;
  }
  std::uint8_t Byte() {
    Need(1, 1, "the pass byte");
    const auto v = static_cast<std::uint8_t>(rest_.front());
    rest_.remove_prefix(1);
    return v;
  }
  std::string Bytes() {
    const std::uint64_t n = Word();
    Need(n, 1, "a string");
    std::string s(rest_.substr(0, n));
    rest_.remove_prefix(n);
    return s;
  }
  std::vector<double> Doubles() {
    const std::uint64_t n = Word();
    Need(n, 8, "a list of numbers");
    std::vector<double> v(n);
    for (double& x : v) x = std::bit_cast<double>(Word());
    return v;
  }
  std::size_t left() const { return rest_.size(); }

 private:
  /// Throws unless `count` items of `size` bytes each are left.
  void Need(std::uint64_t count, std::size_t size, const char* what) const {
    if (count > rest_.size() / size)
      throw std::invalid_argument(fmt::format("DecodeRunRecord: the bytes end inside {} ({} left)", what, rest_.size()));
  }
  std::string_view rest_;
};

}  // namespace

std::string EncodeRunRecord(const RunRecord& r) {
  std::string s;
  PutWord(s, static_cast<std::uint64_t>(r.run));
  PutWord(s, r.seed);
  PutDoubles(s, r.parameters);
  PutBytes(s, r.status);
  PutDoubles(s, r.metrics);
  s.push_back(r.pass ? 1 : 0);
  PutBytes(s, r.reason);
  return s;
}

RunRecord DecodeRunRecord(std::string_view bytes) {
  RecordReader in(bytes);
  RunRecord r;
  r.run = static_cast<long>(in.Word());
  r.seed = in.Word();
  r.parameters = in.Doubles();
  r.status = in.Bytes();
  r.metrics = in.Doubles();
  const std::uint8_t pass = in.Byte();
  if (pass > 1) throw std::invalid_argument(fmt::format("DecodeRunRecord: pass byte {} is neither 0 nor 1", static_cast<int>(pass)));
  r.pass = pass == 1;
  r.reason = in.Bytes();
  if (in.left() != 0) throw std::invalid_argument(fmt::format("DecodeRunRecord: {} bytes after the record", in.left()));
  return r;
}

nlohmann::json AggregateRuns(const CampaignHeader& h, const std::vector<RunRecord>& runs) {
  const long n = static_cast<long>(runs.size());
  const long k = std::count_if(runs.begin(), runs.end(), [](const RunRecord& r) { return r.pass; });
  nlohmann::json a;
  a["campaign"] = h.name;
  a["runs"] = n;
  a["runs_planned"] = h.runs;
  a["complete"] = n == h.runs;
  a["passed"] = k;
  // Wilson score interval, 95 % (z = Φ⁻¹(0.975)).
  constexpr double z = 1.959963984540054;
  if (n > 0) {
    const double nd = static_cast<double>(n), p = static_cast<double>(k) / nd;
    const double denom = 1 + z * z / nd, centre = (p + z * z / (2 * nd)) / denom;
    const double half = z * std::sqrt(p * (1 - p) / nd + z * z / (4 * nd * nd)) / denom;
    a["success_rate"] = p;
    a["success_rate_wilson95"] = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  } else {
    a["success_rate"] = nullptr;
    a["success_rate_wilson95"] = nullptr;
  }
  std::map<std::string, long> statuses;
  for (const RunRecord& r : runs) ++statuses[r.status];
  a["status_counts"] = statuses;
  nlohmann::json metrics = nlohmann::json::object();
  for (std::size_t m = 0; m < h.metrics.size(); ++m) {
    std::vector<double> v;
    for (const RunRecord& r : runs)
      if (std::isfinite(r.metrics[m])) v.push_back(r.metrics[m]);
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (const double x : v) sum += x;
    nlohmann::json s = {{"count", v.size()},
                        {"mean", Num(v.empty() ? kNaN : sum / static_cast<double>(v.size()))},
                        {"min", Num(v.empty() ? kNaN : v.front())},
                        {"p5", Num(Percentile(v, 0.05))},
                        {"p50", Num(Percentile(v, 0.50))},
                        {"p95", Num(Percentile(v, 0.95))},
                        {"max", Num(v.empty() ? kNaN : v.back())}};
    metrics[h.metrics[m]] = s;
  }
  a["metrics"] = metrics;
  // Worst runs: failed runs first, then by worst_by, largest first (NaN counts as worst); ties by index.
  const auto wi = std::find(h.metrics.begin(), h.metrics.end(), h.worst_by);
  const std::size_t w = static_cast<std::size_t>(wi - h.metrics.begin());
  std::vector<const RunRecord*> order;
  for (const RunRecord& r : runs) order.push_back(&r);
  const auto key = [&](const RunRecord* r) {
    const double v = wi == h.metrics.end() ? 0.0 : r->metrics[w];
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  std::sort(order.begin(), order.end(), [&](const RunRecord* x, const RunRecord* y) {
    if (x->pass != y->pass) return !x->pass;
    const double kx = key(x), ky = key(y);
    if (kx != ky) return kx > ky;
    return x->run < y->run;
  });
  nlohmann::json worst = nlohmann::json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(10, order.size()); ++i) {
    const RunRecord& r = *order[i];
    nlohmann::json e = {{"run", r.run}, {"status", r.status}, {"pass", r.pass}};
    nlohmann::json params = nlohmann::json::object();
    for (std::size_t p = 0; p < h.parameters.size(); ++p) params[h.parameters[p]] = Num(r.parameters[p]);
    e["parameters"] = params;
    if (wi != h.metrics.end()) e[h.worst_by] = Num(r.metrics[w]);
    worst.push_back(e);
  }
  a["worst_by"] = h.worst_by;
  a["worst_runs"] = worst;
  return a;
}

}  // namespace tiltrotor
