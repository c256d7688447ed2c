// SPDX-License-Identifier: GPL-3.0-or-later
// Measured alternatives for the hot spots of the full-model RK4 step (docs/PERFORMANCE.md,
// "Suggestions"). Each BM_Alt_* pair times the library's code and a rewritten copy of it on the same
// input; BM_Alt_Rk4Step times a faithful replica of Model<double>::QuaternionDerivative (checked
// against the library at start-up) with the library's components and with the rewritten ones.
// The rewrites are physically identical; they only avoid 3-vector temporaries that GCC 12 spills to
// the stack in pieces and reloads as wider vectors (store-to-load forwarding stalls), and they
// accumulate a component's wrench locally instead of through the aliasable Wrench* between terms.
// Delete this file once the library has taken (or rejected) the rewrites.
#include <benchmark/benchmark.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/model/components/aero_drag.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"

namespace {

using namespace tiltrotor;  // NOLINT(google-build-using-namespace): benchmark file
namespace odeint = boost::numeric::odeint;
using Components = std::vector<std::unique_ptr<ForceMomentComponent<double>>>;

// ---------------------------------------------------------------------------------------------
// Rewritten components (double only; same physics, same evaluation order within the component).
// ---------------------------------------------------------------------------------------------

/// RotorThrust with the hub positions stored as Vector3<T> (no per-call cast copy) and the wrench
/// summed locally.
class RotorThrustAlt final : public ForceMomentComponent<double> {
 public:
  explicit RotorThrustAlt(const std::array<RotorParams, 3>& rotors) : ForceMomentComponent<double>("rotor_thrust") {
    for (int i = 0; i < 3; ++i) {
      k_T_[i] = rotors[i].k_T;
      r_B_[i] = rotors[i].position_B;
    }
  }

 private:
  void DoCalcAndAdd(const ComponentInput<double>& in, Wrench<double>* w) const override {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<double>& rk = in.rotors[i];
      const Eigen::Vector3d Fi = (k_T_[i] * rk.omega * rk.omega) * rk.n_B;
      F += Fi;
      M += r_B_[i].cross(Fi);
    }
    w->F_B += F;
    w->M_B += M;
  }
  std::array<double, 3> k_T_{};
  std::array<Eigen::Vector3d, 3> r_B_{};
};

/// RotorHForce likewise.
class RotorHForceAlt final : public ForceMomentComponent<double> {
 public:
  explicit RotorHForceAlt(const std::array<RotorParams, 3>& rotors) : ForceMomentComponent<double>("rotor_h_force") {
    for (int i = 0; i < 3; ++i) {
      k_d_[i] = rotors[i].k_drag;
      r_B_[i] = rotors[i].position_B;
    }
  }

 private:
  void DoCalcAndAdd(const ComponentInput<double>& in, Wrench<double>* w) const override {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<double>& rk = in.rotors[i];
      const Eigen::Vector3d& r = r_B_[i];
      const Eigen::Vector3d v_hub = in.v_WB_B + in.w_NB_B.cross(r);
      const Eigen::Vector3d Fi = (-k_d_[i] * rk.omega) * (v_hub - rk.n_B.dot(v_hub) * rk.n_B);
      F += Fi;
      M += r.cross(Fi);
    }
    w->F_B += F;
    w->M_B += M;
  }
  std::array<double, 3> k_d_{};
  std::array<Eigen::Vector3d, 3> r_B_{};
};

/// AeroDrag without the `Vector3 t = va; t[j] = 0; F -= k * t;` temporary (scalar updates of the
/// two tangential components instead, bit-identical) and with one division ρ L_ref/μ per call.
class AeroDragAlt final : public ForceMomentComponent<double> {
 public:
  explicit AeroDragAlt(const AeroParams& p) : ForceMomentComponent<double>("aero_drag"), p_(p) {
    for (int j = 0; j < 3; ++j) cd_area_[j] = p.cd[j] * p.area[j];
  }

 private:
  bool DoNeedsAirData() const override { return true; }
  void DoCalcAndAdd(const ComponentInput<double>& in, Wrench<double>* w) const override {
    const Eigen::Vector3d& va = in.v_WB_B;
    const double half_rho = 0.5 * in.air.density;
    const double re_per_speed = in.air.density * p_.reference_length / in.air.viscosity;
    const double va2 = va.squaredNorm();
    double F[3];
    for (int j = 0; j < 3; ++j) F[j] = -(half_rho * cd_area_[j] * std::abs(va[j]) * va[j]);
    for (int j = 0; j < 3; ++j) {
      if (!(p_.wetted_area[j] > 0)) continue;
      const double t2 = va2 - va[j] * va[j];
      if (!(t2 > 0)) continue;
      const double t_norm = std::sqrt(t2);
      const double k = half_rho * SkinFrictionCoefficient(re_per_speed * t_norm) * p_.wetted_area[j] * t_norm;
      for (int i = 0; i < 3; ++i)
        if (i != j) F[i] -= k * va[i];
    }
    const Eigen::Vector3d Fv(F[0], F[1], F[2]);
    w->F_B += Fv;
    w->M_B += p_.center_of_pressure_B.cross(Fv);
  }
  AeroParams p_;
  std::array<double, 3> cd_area_{};
};

// ---------------------------------------------------------------------------------------------
// A replica of Model<double>::QuaternionDerivative (src/model/model.cpp) over a given component list.
// ---------------------------------------------------------------------------------------------

class ReplicaModel {
 public:
  ReplicaModel(const VehicleParams& v, const EnvironmentParams& env, Components components)
      : vehicle_(v), env_(env), components_(std::move(components)) {
    for (const auto& c : components_) needs_air_ = needs_air_ || c->NeedsAirData();
    J_ = v.inertia;
    J_inv_ = v.inertia.inverse();
    inv_mass_ = 1.0 / v.mass;
    air0_ = IsaAtmosphere<double>(env.origin_altitude);
  }
  const VehicleParams& vehicle() const { return vehicle_; }

  Vector13<double> QuaternionDerivative(const Vector13<double>& x, const Vector5<double>& u,
                                        const Vector5<double>& u_dot, const Eigen::Vector3d& wind_N) const {
    const Eigen::Vector4d q = x.segment<4>(6);
    const Eigen::Matrix3d R = RotationFromQuaternion(q);
    const Eigen::Vector3d v = x.segment<3>(3), w = x.segment<3>(10);
    const ComponentInput<double> in = MakeInput(R, v, w, x[2], u, u_dot, wind_N);
    Wrench<double> total;
    for (const auto& c : components_) c->CalcAndAdd(in, &total);
    Vector13<double> xd;
    xd.segment<3>(0) = R * v;
    xd.segment<3>(3) = total.F_B * inv_mass_ - w.cross(v);
    xd.segment<4>(6) = tiltrotor::QuaternionDerivative(q, w);
    xd.segment<3>(10) = J_inv_ * (total.M_B - w.cross(Eigen::Vector3d(J_ * w)));
    return xd;
  }

 private:
  ComponentInput<double> MakeInput(const Eigen::Matrix3d& R_NB, const Eigen::Vector3d& v_NB_B,
                                   const Eigen::Vector3d& w_NB_B, double z_N, const Vector5<double>& u,
                                   const Vector5<double>& u_dot, const Eigen::Vector3d& wind_N) const {
    ComponentInput<double> in;
    in.R_NB = R_NB;
    in.v_NB_B = v_NB_B;
    in.w_NB_B = w_NB_B;
    in.v_WB_B = v_NB_B - R_NB.transpose() * wind_N;
    if (needs_air_) in.air = env_.constant_atmosphere ? air0_ : IsaAtmosphere<double>(env_.origin_altitude - z_N);
    for (int j = 0; j < 2; ++j) {
      const double s = std::sin(u[InputIndex::kDelta + j]), c = std::cos(u[InputIndex::kDelta + j]);
      const double dd = u_dot[InputIndex::kDelta + j];
      in.rotors[j].n_B << s, 0.0, -c;
      in.rotors[j].n_dot_B << dd * c, 0.0, dd * s;
    }
    in.rotors[kBack].n_B << 0.0, 0.0, -1.0;
    in.rotors[kBack].n_dot_B.setZero();
    for (int i = 0; i < 3; ++i) {
      in.rotors[i].omega = u[InputIndex::kOmega + i];
      in.rotors[i].omega_dot = u_dot[InputIndex::kOmega + i];
    }
    return in;
  }

  VehicleParams vehicle_;
  EnvironmentParams env_;
  Components components_;
  bool needs_air_ = false;
  Eigen::Matrix3d J_, J_inv_;
  double inv_mass_ = 1;
  AirData<double> air0_{};
};

// ---------------------------------------------------------------------------------------------
// Fixture: the full TT-1 model and the perturbed hover point of bench_model.cpp (same numbers).
// ---------------------------------------------------------------------------------------------

struct AltFixture {
  VehicleParams vehicle;
  EnvironmentParams env;
  std::unique_ptr<Model<double>> model;
  std::unique_ptr<ReplicaModel> replica_lib, replica_alt;
  Components lib, alt;  ///< the six components, library and rewritten (index = evaluation order)
  Vector13<double> s;
  Vector5<double> u, cmd, u_dot;
  Eigen::Vector3d wind_N;
  ComponentInput<double> input;  ///< the ComponentInput at (s, u, u_dot, wind_N)
};

Components AltComponents(const VehicleParams& v, const EnvironmentParams& env) {
  Components c = MakeComponents<double>(v, env);
  for (auto& p : c) {
    if (p->name() == "rotor_thrust") p = std::make_unique<RotorThrustAlt>(v.rotors);
    if (p->name() == "aero_drag") p = std::make_unique<AeroDragAlt>(v.aero);
    if (p->name() == "rotor_h_force") p = std::make_unique<RotorHForceAlt>(v.rotors);
  }
  return c;
}

std::unique_ptr<AltFixture> MakeAltFixture() {
  auto f = std::make_unique<AltFixture>();
  f->vehicle = LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml");
  f->vehicle.components = ComponentSwitches{true, true, true, true, true, true};
  f->model = std::make_unique<Model<double>>(f->vehicle, f->env);
  const HoverTrim trim = SolveHoverTrim(*f->model);
  Vector12<double> dx;
  dx << 0.10, -0.05, 0.02, 0.40, -0.20, 0.10, 0.02, -0.015, 0.03, 0.05, -0.04, 0.03;
  f->s = QuaternionStateFromEulerState(trim.x + dx);
  f->cmd = SaturateCommand(f->vehicle, trim.u);
  f->u = trim.u;
  f->u[0] *= 1.010;
  f->u[1] *= 0.992;
  f->u[2] *= 1.005;
  f->u[3] += 0.010;
  f->u[4] -= 0.012;
  f->u_dot = ActuatorRates<double>(f->vehicle, f->u, f->cmd);
  f->wind_N << 1.5, -0.8, 0.2;
  f->lib = MakeComponents<double>(f->vehicle, f->env);
  f->alt = AltComponents(f->vehicle, f->env);
  f->replica_lib = std::make_unique<ReplicaModel>(f->vehicle, f->env, MakeComponents<double>(f->vehicle, f->env));
  f->replica_alt = std::make_unique<ReplicaModel>(f->vehicle, f->env, AltComponents(f->vehicle, f->env));

  ComponentInput<double>& in = f->input;  // as Model::MakeInput builds it
  in.R_NB = RotationFromQuaternion<double>(f->s.segment<4>(6));
  in.v_NB_B = f->s.segment<3>(3);
  in.w_NB_B = f->s.segment<3>(10);
  in.v_WB_B = in.v_NB_B - in.R_NB.transpose() * f->wind_N;
  in.air = IsaAtmosphere<double>(f->env.origin_altitude - f->s[2]);
  for (int j = 0; j < 2; ++j) {
    const double sd = std::sin(f->u[3 + j]), cd = std::cos(f->u[3 + j]);
    in.rotors[j].n_B << sd, 0, -cd;
    in.rotors[j].n_dot_B << f->u_dot[3 + j] * cd, 0, f->u_dot[3 + j] * sd;
  }
  in.rotors[kBack].n_B << 0, 0, -1;
  in.rotors[kBack].n_dot_B.setZero();
  for (int i = 0; i < 3; ++i) {
    in.rotors[i].omega = f->u[i];
    in.rotors[i].omega_dot = f->u_dot[i];
  }

  // The replica with the library's components must reproduce the library exactly, and the rewrite
  // must agree to rounding; otherwise the comparison means nothing.
  const Vector13<double> ref = f->model->QuaternionDerivative(f->s, f->u, f->u_dot, f->wind_N);
  const double e_lib = (f->replica_lib->QuaternionDerivative(f->s, f->u, f->u_dot, f->wind_N) - ref).norm();
  const double e_alt = (f->replica_alt->QuaternionDerivative(f->s, f->u, f->u_dot, f->wind_N) - ref).norm();
  if (!(e_lib <= 1e-14 * ref.norm() && e_alt <= 1e-13 * ref.norm()))
    throw std::runtime_error("replica disagrees with the library: " + std::to_string(e_lib) + ", " +
                             std::to_string(e_alt));
  for (std::size_t i = 0; i < f->lib.size(); ++i) {
    const Wrench<double> a = f->lib[i]->Calc(in), b = f->alt[i]->Calc(in);
    const double scale = a.F_B.norm() + a.M_B.norm();
    if (!((a.F_B - b.F_B).norm() + (a.M_B - b.M_B).norm() <= 1e-13 * scale))
      throw std::runtime_error("rewritten component disagrees: " + f->lib[i]->name());
  }
  return f;
}

const AltFixture* GetAlt(benchmark::State& state) {
  static const std::unique_ptr<AltFixture> fixture = []() -> std::unique_ptr<AltFixture> {
    try {
      return MakeAltFixture();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "alternatives fixture: %s\n", e.what());
      return nullptr;
    }
  }();
  if (!fixture) state.SkipWithError("fixture setup failed (see stderr)");
  return fixture.get();
}

// ---------------------------------------------------------------------------------------------
// Benchmarks.
// ---------------------------------------------------------------------------------------------

/// One component's CalcAndAdd: range(0) = component index, range(1) = 0 library / 1 rewrite.
void BM_Alt_Component(benchmark::State& state) {
  const AltFixture* f = GetAlt(state);
  if (!f) return;
  const auto idx = static_cast<std::size_t>(state.range(0));
  const auto& c = state.range(1) == 0 ? *f->lib.at(idx) : *f->alt.at(idx);
  state.SetLabel(c.name() + (state.range(1) == 0 ? " (library)" : " (rewrite)"));
  ComponentInput<double> in = f->input;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    Wrench<double> w;
    c.CalcAndAdd(in, &w);
    benchmark::DoNotOptimize(w);
  }
  state.SetItemsProcessed(state.iterations());
}

using SimState = Eigen::Matrix<double, 18, 1>;
using Rk4 = odeint::runge_kutta4<SimState, double, SimState, double, odeint::vector_space_algebra>;

/// The simulator's Rhs (src/sim/simulator.cpp) over a ReplicaModel.
struct ReplicaRhs {
  const ReplicaModel& model;
  const WindField& wind;
  Vector5<double> cmd;
  void operator()(const SimState& s, SimState& ds, double t) const {
    const Vector5<double> ud = ActuatorRates<double>(model.vehicle(), s.tail<5>(), cmd);
    ds.head<13>() = model.QuaternionDerivative(s.head<13>(), s.tail<5>(), ud, wind.At(t));
    ds.tail<5>() = ud;
  }
};

/// range(0) = 0: replica with the library's components; 1: with the rewritten ones.
void BM_Alt_QuaternionDerivative(benchmark::State& state) {
  const AltFixture* f = GetAlt(state);
  if (!f) return;
  const ReplicaModel& m = state.range(0) == 0 ? *f->replica_lib : *f->replica_alt;
  state.SetLabel(state.range(0) == 0 ? "replica, library components" : "replica, rewritten components");
  Vector13<double> s = f->s;
  Vector5<double> u = f->u, ud = f->u_dot;
  Eigen::Vector3d wind = f->wind_N;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(ud);
    benchmark::DoNotOptimize(wind);
    Vector13<double> xd = m.QuaternionDerivative(s, u, ud, wind);
    benchmark::DoNotOptimize(xd);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Alt_Rk4Step(benchmark::State& state) {
  const AltFixture* f = GetAlt(state);
  if (!f) return;
  const ReplicaModel& m = state.range(0) == 0 ? *f->replica_lib : *f->replica_alt;
  state.SetLabel(state.range(0) == 0 ? "replica, library components" : "replica, rewritten components");
  WindParams wp;
  wp.constant_N = f->wind_N;
  const WindField wind(wp, 10);
  const ReplicaRhs rhs{m, wind, f->cmd};
  Rk4 rk4;
  SimState s0;
  s0.head<13>() = f->s;
  s0.tail<5>() = f->u;
  double t = 0.5;
  for (auto _ : state) {
    SimState s = s0;
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(t);
    rk4.do_step(rhs, s, t, 1e-3);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_Alt_Component)->ArgsProduct({{1, 4, 5}, {0, 1}});
BENCHMARK(BM_Alt_QuaternionDerivative)->Arg(0)->Arg(1);
BENCHMARK(BM_Alt_Rk4Step)->Arg(0)->Arg(1);

}  // namespace
