// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiltrotor {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

WindParams Turbulent(const Eigen::Vector3d& sigma, const Eigen::Vector3d& scale_length,
                     double airspeed, double sample_rate, std::uint64_t seed) {
  TurbulenceParams t;
  t.sigma = sigma;
  t.scale_length = scale_length;
  t.airspeed = airspeed;
  t.sample_rate = sample_rate;
  t.seed = seed;
  WindParams p;
  p.turbulence = t;
  return p;
}

/// Wind at the sample times k/rate, k = 0 … n − 1.
std::vector<Eigen::Vector3d> Samples(const WindField& f, double rate, std::size_t n) {
  std::vector<Eigen::Vector3d> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = f.At(static_cast<double>(k) / rate);
  return out;
}

// ---- constant wind and gusts ----

TEST(WindConstantGust, ConstantWindIsReturnedExactly) {
  WindParams p;
  p.constant_N = {3.25, -1.5, 0.125};
  const WindField f(p, 10);
  for (double t : {-1.0, 0.0, 0.37, 5.0, 10.0, 1e6}) EXPECT_EQ(f.At(t), p.constant_N) << t;
  EXPECT_EQ(WindField().At(2.0), Eigen::Vector3d::Zero());
}

TEST(WindConstantGust, OneMinusCosineShape) {
  WindParams p;
  const Eigen::Vector3d a{3, -2, 1};
  p.gusts.push_back({.t_start = 2, .duration = 4, .amplitude_N = a});
  const WindField f(p, 10);
  // Outside [2, 6] the gust term is skipped, and at the ends 1 − cos(0) = 1 − cos(2π) = 0 exactly.
  for (double t : {0.0, 1.999, 2.0, 6.0, 6.001, 9.0}) EXPECT_EQ(f.At(t), Eigen::Vector3d::Zero());
  // Middle: ½ A (1 − cos π) = A, and cos(π) rounds to −1 exactly in double.
  EXPECT_EQ(f.At(4.0), a);
  // Quarter and three-quarter points: ½ A (1 − cos(π/2)); cos(π/2) ≈ 6e-17 in double.
  EXPECT_LT((f.At(3.0) - 0.5 * a).norm(), 1e-15);
  EXPECT_LT((f.At(5.0) - 0.5 * a).norm(), 1e-15);
  // Symmetric about the middle, up to the rounding of the phase (t − 2)/4 (a few 1e-16, times
  // |dw/ds| ≤ π |A| ≈ 12 m/s).
  EXPECT_LT((f.At(3.3) - f.At(4.7)).norm(), 1e-14);
}

TEST(WindConstantGust, GustsSuperposeOnTheMeanWind) {
  WindParams p;
  p.constant_N = {1, 2, 3};
  p.gusts.push_back({.t_start = 0, .duration = 2, .amplitude_N = {2, 0, 0}});
  p.gusts.push_back({.t_start = 1, .duration = 2, .amplitude_N = {0, 0, -4}});
  const WindField f(p, 5);
  // t = 1.5: gust 1 at phase 3/4 → ½·2·(1 − cos(3π/2)) = 1; gust 2 at phase 1/4 → ½·(−4)·1 = −2.
  EXPECT_LT((f.At(1.5) - Eigen::Vector3d(2, 2, 1)).norm(), 1e-15);
  // t = 2: gust 1 ends (0), gust 2 peaks (−4).
  EXPECT_LT((f.At(2.0) - Eigen::Vector3d(1, 2, -1)).norm(), 1e-15);
  // t = 0.5: only gust 1, at phase 1/4 → 1.
  EXPECT_LT((f.At(0.5) - Eigen::Vector3d(2, 2, 3)).norm(), 1e-15);
  EXPECT_EQ(f.At(3.5), p.constant_N);
}

// ---- turbulence: reproducibility, axes, interpolation ----

TEST(WindTurbulenceSeed, SameSeedIsBitIdenticalOtherSeedDiffers) {
  const Eigen::Vector3d sigma{1.5, 1, 0.8}, scale{200, 200, 50};
  const WindField a(Turbulent(sigma, scale, 10, 50, 7), 20);
  const WindField b(Turbulent(sigma, scale, 10, 50, 7), 20);
  const WindField c(Turbulent(sigma, scale, 10, 50, 8), 20);
  std::size_t identical = 0, equal_to_other_seed = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 50.0;
    identical += a.At(t) == b.At(t);
    for (int i = 0; i < 3; ++i) equal_to_other_seed += a.At(t)(i) == c.At(t)(i);
  }
  EXPECT_EQ(identical, 1001u);
  EXPECT_EQ(equal_to_other_seed, 0u);  // continuous random values: any coincidence means reuse
}

TEST(WindTurbulenceAxes, LongitudinalAxisFollowsTheMeanWind) {
  const Eigen::Vector3d sigma{2, 1, 0.5}, scale{100, 60, 30};
  WindParams north = Turbulent(sigma, scale, 10, 20, 3), east = north;
  north.constant_N = {10, 0, 0};
  east.constant_N = {0, 10, 0};
  const WindField fn(north, 10), fe(east, 10);
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 20.0;
    const Eigen::Vector3d n = fn.At(t) - north.constant_N, e = fe.At(t) - east.constant_N;
    // Same seed and airspeed → same (u, v, w). Mean wind north: (u, v, w) = (N, E, D); mean wind
    // east: u = E, v = −N (right-handed with z down: u × v = down), w = D. The 1e-13 m/s bound
    // covers rounding when the 10 m/s mean wind is added and subtracted (ulp(10) ≈ 2e-15).
    EXPECT_NEAR(e.y(), n.x(), 1e-13);
    EXPECT_NEAR(-e.x(), n.y(), 1e-13);
    EXPECT_NEAR(e.z(), n.z(), 1e-13);
  }
}

TEST(WindTurbulenceAxes, AirspeedDefaultsToMeanWindSpeedAtLeastOne) {
  const Eigen::Vector3d sigma{2, 1, 0.5}, scale{100, 60, 30};
  WindParams set = Turbulent(sigma, scale, 5, 20, 3), unset = set;
  set.constant_N = unset.constant_N = {3, 4, 0};  // |w| = 5 m/s
  unset.turbulence->airspeed.reset();
  EXPECT_EQ(WindField(set, 10).At(3.3), WindField(unset, 10).At(3.3));

  set.turbulence->airspeed = 1;  // calm: |w| = 0.5 m/s < 1 m/s, longitudinal axis north
  set.constant_N = unset.constant_N = {0, 0, 0.5};
  EXPECT_EQ(WindField(set, 10).At(3.3), WindField(unset, 10).At(3.3));
  // A different airspeed does change the realisation (sanity check of the comparison above).
  set.turbulence->airspeed = 2;
  EXPECT_NE(WindField(set, 10).At(3.3), WindField(unset, 10).At(3.3));
}

TEST(WindTurbulenceInterpolation, LinearBetweenSamplesClampedAtTheEnds) {
  const WindField f(Turbulent({2, 1, 0.5}, {100, 60, 30}, 10, 10, 5), 1);  // samples 0, 0.1 … 1
  EXPECT_EQ(f.At(-3), f.At(0));
  EXPECT_EQ(f.At(1.7), f.At(1));
  EXPECT_EQ(f.At(1e9), f.At(1));
  // Mid-point and 30 % point of a sample interval; the only error is the rounding of t/dt.
  EXPECT_LT((f.At(0.25) - 0.5 * (f.At(0.2) + f.At(0.3))).norm(), 1e-12);
  EXPECT_LT((f.At(0.53) - (0.7 * f.At(0.5) + 0.3 * f.At(0.6))).norm(), 1e-12);
  EXPECT_TRUE(f.At(kNan).array().isNaN().all());
}

// ---- Dryden statistics ----

// Field for the statistics tests: V = 10 m/s, L = (200, 200, 50) m, i.e. correlation times
// T = L/V = (20, 20, 5) s, over T_total = 20000 s (1000 T_u, 4000 T_w) at 10 Hz (dt = T_w/50;
// the discretisation is exact, so the rate does not bias the statistics). Distinct σ per axis
// catch swapped components. Mean wind zero → (u, v, w) = (north, east, down).
constexpr double kV = 10, kTotal = 20000, kRate = 10;
const Eigen::Vector3d kSigma{2, 1.5, 1}, kScale{200, 200, 50};

const std::vector<Eigen::Vector3d>& DrydenSamples() {
  static const std::vector<Eigen::Vector3d> samples =
      Samples(WindField(Turbulent(kSigma, kScale, kV, kRate, 2024), kTotal), kRate,
              static_cast<std::size_t>(kTotal * kRate) + 1);
  return samples;
}

double MeanSquare(int c) {
  double s = 0;
  for (const auto& x : DrydenSamples()) s += x(c) * x(c);
  return s / static_cast<double>(DrydenSamples().size());
}

/// Sample autocorrelation coefficient of component c at lag tau [s] (the true mean is zero).
double Autocorrelation(int c, double tau) {
  const auto& x = DrydenSamples();
  const auto k = static_cast<std::size_t>(std::lround(tau * kRate));
  double s = 0;
  for (std::size_t i = 0; i + k < x.size(); ++i) s += x[i](c) * x[i + k](c);
  return s / static_cast<double>(x.size() - k) / MeanSquare(c);
}

double LongitudinalRho(double tau, double t_corr) { return std::exp(-std::abs(tau) / t_corr); }
double TransverseRho(double tau, double t_corr) {
  const double x = std::abs(tau) / t_corr;
  return (1 - x / 2) * std::exp(-x);
}

/// Bartlett's large-sample variance of the sample autocorrelation coefficient at lag tau of a
/// Gaussian process with autocorrelation coefficient rho, observed over kTotal [s]:
/// (1/T_total) ∫ [ρ(s)² + ρ(s+τ)ρ(s−τ) − 4ρ(τ)ρ(s)ρ(s−τ) + 2ρ(τ)²ρ(s)²] ds
/// (evaluated by the rectangle rule over ±30 T; the integrand is negligible beyond).
double BartlettVariance(const std::function<double(double)>& rho, double tau, double t_corr) {
  const double ds = t_corr / 100;
  double sum = 0;
  for (int i = -3000; i <= 3000; ++i) {
    const double s = i * ds;
    sum += rho(s) * rho(s) + rho(s + tau) * rho(s - tau) - 4 * rho(tau) * rho(s) * rho(s - tau) +
           2 * rho(tau) * rho(tau) * rho(s) * rho(s);
  }
  return sum * ds / kTotal;
}

// The statistical bounds are 5 standard deviations of the estimator (a Monte Carlo over 160 seeds
// confirmed the predicted standard deviations to ±15 %), so the seeded test is not brittle to a
// change of seed or standard library, yet each bound excludes a factor-of-2 error in σ² or L.

TEST(WindDrydenStatistics, MeanIsZero) {
  // Std of the time average of a process with autocorrelation R: σ √(∫R/σ² dτ / T_total), with
  // ∫ e^{−|τ|/T} dτ = 2T (u) and ∫ (1 − |τ|/2T) e^{−|τ|/T} dτ = T (v, w).
  const Eigen::Vector3d integral_scale{2 * kScale(0) / kV, kScale(1) / kV, kScale(2) / kV};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : DrydenSamples()) mean += x;
  mean /= static_cast<double>(DrydenSamples().size());
  for (int c = 0; c < 3; ++c) {
    const double sd = kSigma(c) * std::sqrt(integral_scale(c) / kTotal);  // 0.089, 0.047, 0.016
    EXPECT_NEAR(mean(c), 0, 5 * sd) << "component " << c;
  }
}

TEST(WindDrydenStatistics, VarianceMatchesSigma) {
  // Relative std of the mean square of a Gaussian process: √(2 ∫ρ² dτ / T_total), with
  // ∫ e^{−2|τ|/T} dτ = T (u) and ∫ (1 − |τ|/2T)² e^{−2|τ|/T} dτ = 5T/8 (v, w):
  // √(2 T_u/T_total) = 0.045, √(1.25 T_v/T_total) = 0.035, √(1.25 T_w/T_total) = 0.018.
  const Eigen::Vector3d rel_sd{std::sqrt(2 * kScale(0) / kV / kTotal),
                               std::sqrt(1.25 * kScale(1) / kV / kTotal),
                               std::sqrt(1.25 * kScale(2) / kV / kTotal)};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(MeanSquare(c) / (kSigma(c) * kSigma(c)), 1, 5 * rel_sd(c)) << "component " << c;
  }
}

TEST(WindDrydenStatistics, LongitudinalCorrelationTimeIsLuOverV) {
  // Exponential fit at lag τ = T_u = L_u/V: ρ(T_u) = e^{−1}, fitted time T̂ = −τ / ln ρ̂(τ).
  const double t_u = kScale(0) / kV;
  const auto rho = [t_u](double s) { return LongitudinalRho(s, t_u); };
  const double bound = 5 * std::sqrt(BartlettVariance(rho, t_u, t_u));  // 5 × 0.024
  const double rho_hat = Autocorrelation(0, t_u);
  EXPECT_NEAR(rho_hat, std::exp(-1), bound);
  // The same bound on the fitted correlation time, T̂ ∈ [0.71, 1.40] T_u (2 T_u or T_u/2 fails).
  const double t_fit = -t_u / std::log(rho_hat);
  EXPECT_GT(t_fit, -t_u / std::log(std::exp(-1) - bound));
  EXPECT_LT(t_fit, -t_u / std::log(std::exp(-1) + bound));
}

TEST(WindDrydenStatistics, TransverseAutocorrelationIsDryden) {
  // R(ξ)/σ² = (1 − ξ/2L) e^{−ξ/L}: 0.184 at ξ = L and 0 at ξ = 2L (an exponential would give
  // 0.135 there). v checks the lateral scale-length convention (with L_v/2 ρ(L_v) would be 0).
  const double t_v = kScale(1) / kV, t_w = kScale(2) / kV;
  const auto rho_v = [t_v](double s) { return TransverseRho(s, t_v); };
  const auto rho_w = [t_w](double s) { return TransverseRho(s, t_w); };
  for (double tau : {t_v, 2 * t_v}) {
    const double bound = 5 * std::sqrt(BartlettVariance(rho_v, tau, t_v));  // 5 × 0.022
    EXPECT_NEAR(Autocorrelation(1, tau), rho_v(tau), bound) << "v, tau = " << tau;
  }
  for (double tau : {0.5 * t_w, t_w, 2 * t_w}) {
    const double bound = 5 * std::sqrt(BartlettVariance(rho_w, tau, t_w));  // 5 × 0.011
    EXPECT_NEAR(Autocorrelation(2, tau), rho_w(tau), bound) << "w, tau = " << tau;
  }
}

TEST(WindDrydenStatistics, StationaryFromTimeZero) {
  // The first sample is drawn from the stationary distribution: over 2000 seeds the variance of
  // the t = 0 value is σ² within 5 × √(2/2000) = 0.16 (relative); a zero start would give 0.
  constexpr int kSeeds = 2000;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (int s = 0; s < kSeeds; ++s) {
    const WindField f(Turbulent(kSigma, kScale, kV, kRate, static_cast<std::uint64_t>(s)), 0);
    sum_sq += f.At(0).cwiseAbs2();
  }
  const Eigen::Vector3d rel = (sum_sq / kSeeds).cwiseQuotient(kSigma.cwiseAbs2());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rel(c), 1, 5 * std::sqrt(2.0 / kSeeds)) << c;
}

// ---- MIL-F-8785C low-altitude parameters ----

TEST(WindLowAltitude, FiftyFeetModerate) {
  // h = 50 ft = 15.24 m, W20 = 15.4 m/s (moderate):
  //   σ_w = 0.1 · 15.4 = 1.54 m/s; d = 0.177 + 0.000823 · 50 = 0.21815;
  //   d^0.4 = e^{0.4 ln 0.21815} = e^{0.4 · (−1.522572)} = 0.543879 → σ_u = σ_v = 2.831513 m/s;
  //   d^1.2 = e^{−1.827087} = 0.160882 → L_u = L_v = 50/0.160882 = 310.7876 ft = 94.72807 m;
  //   L_w = h = 15.24 m.
  const TurbulenceParams p = LowAltitudeTurbulence(15.4, 50 * 0.3048);
  EXPECT_NEAR(p.sigma(0), 2.831513, 1e-6);
  EXPECT_NEAR(p.sigma(1), 2.831513, 1e-6);
  EXPECT_NEAR(p.sigma(2), 1.54, 1e-12);
  EXPECT_NEAR(p.scale_length(0), 94.72807, 1e-5);
  EXPECT_NEAR(p.scale_length(1), 94.72807, 1e-5);
  EXPECT_NEAR(p.scale_length(2), 15.24, 1e-12);
}

TEST(WindLowAltitude, AltitudeClampedToModelRange) {
  // At the 1000 ft cap d = 0.177 + 0.823 = 1: σ_u = σ_v = σ_w = 0.1 W20 and L_u = L_v = L_w = h;
  // above it the values stay there (the 1e-12 bounds cover rounding of the ft ↔ m conversions).
  for (double h : {304.8, 2000.0, 1e6}) {
    const TurbulenceParams top = LowAltitudeTurbulence(7.7, h);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(top.sigma(i), 0.77, 1e-12) << h;
      EXPECT_NEAR(top.scale_length(i), 304.8, 1e-12) << h;
    }
  }
  EXPECT_EQ(LowAltitudeTurbulence(7.7, 2000).scale_length,
            LowAltitudeTurbulence(7.7, 1e6).scale_length);
  const TurbulenceParams bottom = LowAltitudeTurbulence(7.7, 3);
  EXPECT_NEAR(bottom.scale_length(2), 3, 1e-12);
  EXPECT_EQ(LowAltitudeTurbulence(7.7, -1).sigma, bottom.sigma);
  EXPECT_EQ(LowAltitudeTurbulence(7.7, 0.5).scale_length, bottom.scale_length);
}

// ---- validation ----

/// Expects fn to throw std::invalid_argument whose message contains every one of parts.
void ExpectInvalid(const std::function<void()>& fn, const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected one mentioning " << parts.front();
  } catch (const std::invalid_argument& e) {
    for (const std::string& s : parts) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what() << " lacks " << s;
    }
  }
}

TEST(WindValidation, InvalidParametersThrowNamingTheField) {
  const WindParams good = Turbulent({1, 1, 1}, {200, 200, 50}, 10, 100, 1);
  const auto expect = [&](const std::function<void(WindParams&)>& edit, double duration,
                          const std::vector<std::string>& parts) {
    WindParams p = good;
    edit(p);
    ExpectInvalid([&] { static_cast<void>(WindField(p, duration)); }, parts);
  };
  const auto none = [](WindParams&) {};
  expect(none, -1, {"duration", "-1"});
  expect(none, kNan, {"duration", "nan"});
  expect([](WindParams& p) { p.constant_N.z() = kInf; }, 1, {"constant_N[2]", "inf"});
  expect([](WindParams& p) { p.turbulence->sigma.y() = -0.5; }, 1, {"sigma[1]", "-0.5"});
  expect([](WindParams& p) { p.turbulence->sigma.x() = kNan; }, 1, {"sigma[0]", "nan"});
  expect([](WindParams& p) { p.turbulence->scale_length.z() = 0; }, 1, {"scale_length[2]", "0"});
  expect([](WindParams& p) { p.turbulence->scale_length.x() = -3; }, 1, {"scale_length[0]", "-3"});
  expect([](WindParams& p) { p.turbulence->sample_rate = 0; }, 1, {"sample_rate", "0"});
  expect([](WindParams& p) { p.turbulence->sample_rate = kInf; }, 1, {"sample_rate", "inf"});
  expect([](WindParams& p) { p.turbulence->airspeed = -2; }, 1, {"airspeed", "-2"});
  expect([](WindParams& p) { p.turbulence->airspeed = 0; }, 1, {"airspeed", "0"});
  expect(
      [](WindParams& p) {
        p.gusts.push_back({});
        p.gusts.push_back({.t_start = 1, .duration = 0});
      },
      1, {"gusts[1].duration", "0"});
  expect([](WindParams& p) { p.gusts.push_back({.t_start = kNan}); }, 1, {"gusts[0].t_start"});
  expect([](WindParams& p) { p.gusts.push_back({.amplitude_N = {0, kNan, 0}}); }, 1,
         {"gusts[0].amplitude_N[1]"});
  ExpectInvalid([] { LowAltitudeTurbulence(-1, 10); }, {"w20", "-1"});
  ExpectInvalid([] { LowAltitudeTurbulence(7.7, kNan); }, {"altitude_agl", "nan"});
}

}  // namespace
}  // namespace tiltrotor
