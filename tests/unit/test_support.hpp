// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared fixtures of the test suite: the MODEL_SPEC §2 example vehicle and a tight simulator.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tiltrotor/io/config.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {
/// The five-input vehicles' input vector [omega_l omega_r omega_b delta_l delta_r] (tests only; it
/// converts to the library's InputVector<double>).
using Vector5d = Eigen::Matrix<double, 5, 1>;
}  // namespace tiltrotor

namespace tiltrotor::test {

inline std::string SourcePath(const std::string& rel) { return std::string(TILTROTOR_SOURCE_DIR) + "/" + rel; }

/// `p.Validate(prefix)` throws a ParameterError for `prefix + field` whose message gives the value
/// (the parameter structs' Validate(prefix): PropellerParams, WingParams, ...).
template <typename Params>
void ExpectRejected(const Params& p, const std::string& field, const std::string& prefix = "") {
  try {
    p.Validate(prefix);
    ADD_FAILURE() << field << ": not rejected";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), prefix + field);
    EXPECT_NE(std::string(e.what()).find(prefix + field + ": value "), std::string::npos) << e.what();
  }
}

/// Expects `load` to throw a ConfigError (and nothing else) at `file`:`line` about `key`, whose message
/// starts with "FILE:LINE:COL: key 'KEY': " and contains each of `pieces` (the value as written and what
/// was expected). Returns the message.
inline std::string ExpectConfigError(const std::function<void()>& load, const std::filesystem::path& file, int line,
                                     const std::string& key, const std::vector<std::string>& pieces) {
  try {
    load();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file.string()) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_EQ(what.rfind(file.string() + ":" + std::to_string(line) + ":", 0), 0u) << what;
    EXPECT_NE(what.find("key '" + key + "'"), std::string::npos) << what;
    for (const std::string& p : pieces) EXPECT_NE(what.find(p), std::string::npos) << "no '" << p << "' in: " << what;
    return what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ConfigError at " << file << ":" << line << " about '" << key
                  << "', got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a ConfigError at " << file << ":" << line << " about '" << key << "', the file loaded";
  return {};
}

/// `text` with lines (1-based) replaced, each by the given text (which may hold several lines).
inline std::string ReplaceLines(const std::string& text, const std::map<int, std::string>& replacements) {
  std::istringstream in(text);
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) {
    const auto it = replacements.find(n);
    out += (it == replacements.end() ? l : it->second) + "\n";
  }
  return out;
}

/// The spec-example vehicle with its aero block switched off (MODEL_SPEC §11: "aero off unless stated").
inline VehicleParams SpecVehicle() {
  VehicleParams v = LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml"));
  v.components.Set("aero_drag", false);
  return v;
}

/// "Sim" of MODEL_SPEC §11: DOPRI 5(4) with rtol = atol = 1e-12 (≤ 1e-10), ideal actuators.
inline SimulationOptions TightOptions(double duration, double output_rate = 100) {
  SimulationOptions o;
  o.duration = duration;
  o.input_rate = 10;  // constant inputs: the update rate only restarts the integrator
  o.output_rate = output_rate;
  o.ideal_actuators = true;
  o.integrator.type = IntegratorType::kDopri5;
  o.integrator.rtol = 1e-12;
  o.integrator.atol = 1e-12;
  return o;
}

/// Simulate a constant input from x0 with TightOptions.
inline SimulationResult SimulateConstant(const Model<double>& model, const Vector12<double>& x0,
                                         const Vector5d& u, double duration, double output_rate = 100) {
  InputSchedule in = InputSchedule::Constant(u);
  InitialConditions init;
  init.x0 = x0;
  return Simulate(model, init, in, WindField(), TightOptions(duration, output_rate));
}

}  // namespace tiltrotor::test
