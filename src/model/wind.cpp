// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "tiltrotor/model/params.hpp"

/// @file
/// Dryden turbulence generation (MIL-F-8785C forms, Taylor's frozen-field hypothesis ξ = V τ).
///
/// Axes: the longitudinal axis u is the horizontal mean-wind direction (north when the horizontal
/// mean wind is below kCalmWind), the lateral axis v is horizontal and 90° clockwise of it seen
/// from above (u × v = down, so v is east for a north-pointing u), and the vertical axis w is NED
/// z (down).
///
/// Each component is σ times a unit-variance stationary Gauss–Markov process, the output y = c·x
/// of a linear shaping filter ẋ = A x + b n driven by unit-intensity white noise n, T = L/V:
///  - u: ẋ = −x/T + √(2/T) n, y = x: R_u(τ) = σ_u² e^{−τ/T}, i.e. the PSD
///    Φ_u(Ω) = σ_u² (2L_u/π) / (1 + (L_u Ω)²).
///  - v, w: A = (1/T) [[0, 1], [−1, −2]], b = [0, 1/√T], c = [1, √3], stationary covariance
///    I/4: the transfer function is (1 + √3 T s)/(1 + T s)², R(τ) = σ² (1 − τ/(2T)) e^{−τ/T},
///    i.e. the PSD Φ(Ω) = σ² (L/π) (1 + 3(LΩ)²)/(1 + (LΩ)²)².
///
/// The filters are sampled exactly at dt = 1/sample_rate: x_{k+1} = Φ x_k + chol(Q) n_k with
/// Φ = e^{A dt} and Q = ∫₀^dt e^{As} b bᵀ e^{Aᵀs} ds (Van Loan), and x_0 is drawn from the
/// stationary distribution, so every sample (including t = 0) has exactly the Dryden statistics.
/// Only the linear interpolation between samples in At() departs from them (variance reduced by
/// O(dt V/L) between samples).
///
/// Random numbers: one std::mt19937_64 seeded with TurbulenceParams::seed feeds a
/// std::normal_distribution<double>, which draws the whole u sequence, then v, then w. The
/// engine is fully specified by the standard but the normal distribution's algorithm is
/// implementation-defined, so a seed reproduces bit-identical turbulence with the same standard
/// library (e.g. libstdc++), not necessarily across standard libraries.

namespace tiltrotor {
namespace {

/// Horizontal mean-wind speed [m/s] below which the longitudinal axis defaults to north.
constexpr double kCalmWind = 1e-6;
/// Default convection speed floor [m/s] (also the speed used in calm air).
constexpr double kMinDefaultAirspeed = 1.0;
constexpr double kMetresPerFoot = 0.3048;

std::string Str(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

[[noreturn]] void Invalid(const std::string& field, const std::string& requirement,
                          const std::string& value) {
  throw std::invalid_argument(field + " must be " + requirement + " (got " + value + ")");
}

void RequireFinite(const std::string& field, double x) {
  if (!std::isfinite(x)) Invalid(field, "finite", Str(x));
}

/// "name[i]" (built by appending: GCC 12 warns spuriously on "literal" + std::string&&).
std::string Indexed(const std::string& name, std::size_t i) {
  return name + '[' + std::to_string(i) + ']';
}

void RequireFinite(const std::string& field, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) RequireFinite(Indexed(field, i), v(i));
}

void RequirePositive(const std::string& field, double x) {
  RequireFinite(field, x);
  if (!(x > 0)) Invalid(field, "> 0", Str(x));
}

void RequireNonNegative(const std::string& field, double x) {
  RequireFinite(field, x);
  if (!(x >= 0)) Invalid(field, ">= 0", Str(x));
}

/// Convection speed V [m/s] of the frozen turbulence field (p.turbulence must be set).
double Airspeed(const WindParams& p) {
  return p.turbulence->airspeed.value_or(std::max(p.constant_N.norm(), kMinDefaultAirspeed));
}

void Validate(const WindParams& p, double duration) {
  RequireNonNegative("WindField duration", duration);
  RequireFinite("WindParams.constant_N", p.constant_N);
  for (std::size_t i = 0; i < p.gusts.size(); ++i) {
    const std::string name = Indexed("WindParams.gusts", i);
    RequireFinite(name + ".t_start", p.gusts[i].t_start);
    RequirePositive(name + ".duration", p.gusts[i].duration);
    RequireFinite(name + ".amplitude_N", p.gusts[i].amplitude_N);
  }
  if (!p.turbulence) return;
  const TurbulenceParams& t = *p.turbulence;
  for (int i = 0; i < 3; ++i) {
    RequireNonNegative(Indexed("WindParams.turbulence.sigma", i), t.sigma(i));
    RequirePositive(Indexed("WindParams.turbulence.scale_length", i), t.scale_length(i));
  }
  if (t.airspeed) RequirePositive("WindParams.turbulence.airspeed", *t.airspeed);
  RequirePositive("WindParams.turbulence.sample_rate", t.sample_rate);
  if (!std::isfinite(1 / t.sample_rate)) {
    Invalid("WindParams.turbulence.sample_rate", "large enough for a finite period",
            Str(t.sample_rate));
  }
  for (int i = 0; i < 3; ++i) {
    const double t_corr = t.scale_length(i) / Airspeed(p);
    if (!(std::isfinite(t_corr) && t_corr > 0 && std::isfinite(1 / t_corr))) {
      Invalid(Indexed("WindParams.turbulence.scale_length", i) + " / airspeed",
              "a finite positive correlation time with a finite inverse", Str(t_corr));
    }
  }
  CheckTurbulenceSamples(t, duration);
}

/// Shaping filter ẋ = A x + b n, y = c·x of a unit-variance process (n: unit white noise).
template <int N> struct ShapingFilter {
  Eigen::Matrix<double, N, N> a;                ///< [1/s]
  Eigen::Matrix<double, N, 1> b;                ///< [1/√s]
  Eigen::Matrix<double, N, 1> c;                ///< output map [-]
  Eigen::Matrix<double, N, N> stationary_chol;  ///< Cholesky factor of the stationary covariance
};

/// Longitudinal Dryden filter with correlation time T = L_u/V [s].
ShapingFilter<1> LongitudinalFilter(double t_corr) {
  ShapingFilter<1> f;
  f.a(0, 0) = -1 / t_corr;
  f.b(0) = std::sqrt(2 / t_corr);
  f.c(0) = 1;
  f.stationary_chol(0, 0) = 1;
  return f;
}

/// Lateral / vertical Dryden filter with time scale T = L/V [s] (see the file comment).
ShapingFilter<2> TransverseFilter(double t_corr) {
  ShapingFilter<2> f;
  f.a << 0, 1 / t_corr, -1 / t_corr, -2 / t_corr;
  f.b << 0, 1 / std::sqrt(t_corr);
  f.c << 1, std::numbers::sqrt3;
  f.stationary_chol = 0.5 * Eigen::Matrix2d::Identity();
  return f;
}

/// Exact zero-order sampling of a shaping filter at period dt [s].
template <int N> struct DiscreteFilter {
  Eigen::Matrix<double, N, N> phi;         ///< e^{A dt}
  Eigen::Matrix<double, N, N> noise_chol;  ///< Cholesky factor of the process-noise covariance
};

template <int N> DiscreteFilter<N> Discretise(const ShapingFilter<N>& f, double dt) {
  using Mat = Eigen::Matrix<double, N, N>;
  // Van Loan (1978): exp([[−A, b bᵀ], [0, Aᵀ]] h) = [[·, Φ⁻¹Q], [0, Φᵀ]]. The exponential is only
  // accurate while ‖A h‖ is moderate (the −A block grows as e^{‖A‖h}), so it is evaluated on a
  // sub-step h = dt/2^k with ‖A h‖∞ ≤ 1/2, followed by k exact doublings
  // Φ(2h) = Φ(h)², Q(2h) = Φ(h) Q(h) Φ(h)ᵀ + Q(h) (sums of positive terms: no cancellation).
  const double a_norm = f.a.cwiseAbs().rowwise().sum().maxCoeff();
  double h = dt;
  int doublings = 0;
  while (a_norm * h > 0.5) {
    h /= 2;
    ++doublings;
  }
  Eigen::Matrix<double, 2 * N, 2 * N> m = Eigen::Matrix<double, 2 * N, 2 * N>::Zero();
  m.template topLeftCorner<N, N>() = -f.a * h;
  m.template topRightCorner<N, N>() = f.b * f.b.transpose() * h;
  m.template bottomRightCorner<N, N>() = f.a.transpose() * h;
  const Eigen::Matrix<double, 2 * N, 2 * N> e = m.exp();
  Mat phi = e.template bottomRightCorner<N, N>().transpose();
  Mat q = phi * e.template topRightCorner<N, N>();
  for (int i = 0; i < doublings; ++i) {
    q = (phi * q * phi.transpose() + q).eval();
    phi = (phi * phi).eval();
  }
  const Eigen::LLT<Mat> llt(0.5 * (q + q.transpose()));
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error(
        "Dryden process-noise covariance is not positive definite (dt = " + Str(dt) + " s)");
  }
  return {phi, llt.matrixL()};
}

/// Adds σ y_k along axis_N to out[k] for a stationary realisation y of the filter sampled at dt.
template <int N>
void AddComponent(const ShapingFilter<N>& f, double dt, double sigma, const Eigen::Vector3d& axis_N,
                  std::mt19937_64& rng, std::vector<Eigen::Vector3d>& out) {
  const DiscreteFilter<N> d = Discretise(f, dt);
  std::normal_distribution<double> normal;
  const auto draw = [&] {
    Eigen::Matrix<double, N, 1> n;
    for (int i = 0; i < N; ++i) n(i) = normal(rng);
    return n;
  };
  Eigen::Matrix<double, N, 1> x = f.stationary_chol * draw();
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (k > 0) x = (d.phi * x + d.noise_chol * draw()).eval();
    out[k] += (sigma * f.c.dot(x)) * axis_N;
  }
}

}  // namespace

TurbulenceParams LowAltitudeTurbulence(double w20, double altitude_agl) {
  RequireNonNegative("LowAltitudeTurbulence w20", w20);
  RequireFinite("LowAltitudeTurbulence altitude_agl", altitude_agl);
  // MIL-F-8785C low-altitude model, valid below 1000 ft; h is clamped to [3 m, 1000 ft].
  const double h_m = std::clamp(altitude_agl, 3.0, 1000 * kMetresPerFoot);
  const double h_ft = h_m / kMetresPerFoot;
  const double d = 0.177 + 0.000823 * h_ft;
  TurbulenceParams p;
  const double sigma_w = 0.1 * w20;  // σ_w/W20 is dimensionless: SI in, SI out
  const double sigma_uv = sigma_w / std::pow(d, 0.4);
  // MIL-F-8785C convention L_v = L_u (MIL-HDBK-1797 writes the same spectrum with its
  // L_v = L_u/2): with this L_v the lateral autocorrelation is σ_v² (1 − ξ/(2L_v)) e^{−ξ/L_v}.
  const double l_uv = h_ft / std::pow(d, 1.2) * kMetresPerFoot;
  p.sigma = {sigma_uv, sigma_uv, sigma_w};
  p.scale_length = {l_uv, l_uv, h_m};
  return p;
}

void CheckTurbulenceSamples(const TurbulenceParams& t, double duration) {
  const double samples = std::ceil(duration * t.sample_rate) + 1;
  if (!(samples <= kMaxTurbulenceSamples))
    throw ParameterError("turbulence.sample_rate",
                         fmt::format("the turbulence sample rate {:g} Hz gives {:.3g} turbulence samples over the "
                                     "duration {:g} s; the limit is {:g} (24 bytes each, 2.4 GB): shorten the "
                                     "duration or lower the rate",
                                     t.sample_rate, samples, duration, kMaxTurbulenceSamples));
}

WindField::WindField(const WindParams& params, double duration) : params_(params) {
  Validate(params_, duration);
  if (!params_.turbulence) return;
  const TurbulenceParams& t = *params_.turbulence;
  const double airspeed = Airspeed(params_);
  dt_ = 1 / t.sample_rate;
  Eigen::Vector3d axis_u{1, 0, 0};
  const Eigen::Vector2d horizontal = params_.constant_N.head<2>();
  if (horizontal.norm() >= kCalmWind) axis_u.head<2>() = horizontal.normalized();
  const Eigen::Vector3d axis_v{-axis_u.y(), axis_u.x(), 0};
  const Eigen::Vector3d axis_w{0, 0, 1};
  const auto n = static_cast<std::size_t>(std::ceil(duration * t.sample_rate)) + 1;
  turb_N_.assign(n, Eigen::Vector3d::Zero());
  std::mt19937_64 rng(t.seed);
  AddComponent(LongitudinalFilter(t.scale_length(0) / airspeed), dt_, t.sigma(0), axis_u, rng,
               turb_N_);
  AddComponent(TransverseFilter(t.scale_length(1) / airspeed), dt_, t.sigma(1), axis_v, rng,
               turb_N_);
  AddComponent(TransverseFilter(t.scale_length(2) / airspeed), dt_, t.sigma(2), axis_w, rng,
               turb_N_);
}

Eigen::Vector3d WindField::At(double t) const {
  if (std::isnan(t)) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d w = params_.constant_N;
  for (const GustParams& g : params_.gusts) {
    const double s = (t - g.t_start) / g.duration;
    if (s >= 0 && s <= 1) w += 0.5 * (1 - std::cos(2 * std::numbers::pi * s)) * g.amplitude_N;
  }
  if (turb_N_.empty()) return w;
  const double s = t / dt_;
  const auto last = static_cast<double>(turb_N_.size() - 1);
  if (s <= 0) return w + turb_N_.front();
  if (s >= last) return w + turb_N_.back();
  const auto k = static_cast<std::size_t>(s);
  const double f = s - static_cast<double>(k);
  return w + (1 - f) * turb_N_[k] + f * turb_N_[k + 1];
}

}  // namespace tiltrotor
