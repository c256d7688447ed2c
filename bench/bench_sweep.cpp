// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign throughput: 10-s closed-loop hover runs of configs/campaigns/pid-hover-robustness.yaml
// and of lqr-hover-robustness.yaml (LQR; also with the Heun integrator instead of the files' RK4), one campaign run per iteration
// (sampling, scenario, model, controller, simulation, metrics), on 1 thread and on a TBB arena of
// 2 threads (items_per_second = runs per second). Shared CPUs: compare medians of repetitions.
#include <benchmark/benchmark.h>

#include <numeric>
#include <string>
#include <vector>

#include "tiltrotor/io/campaign.hpp"

namespace tiltrotor {
namespace {

/// The shipped campaign `name` with 10-s runs and the base scenario's integrator replaced by `integrator`.
Campaign TenSecondCampaign(const char* name, IntegratorType integrator = IntegratorType::kRk4) {
  Campaign c = LoadCampaign(std::string(TILTROTOR_SOURCE_DIR "/configs/campaigns/") + name + "-hover-robustness.yaml");
  c.base.options.duration = 10;
  c.base.options.integrator.type = integrator;
  return c;
}

void BM_CampaignRun(benchmark::State& state, const char* name, IntegratorType integrator = IntegratorType::kRk4) {
  const Campaign c = TenSecondCampaign(name, integrator);
  long i = 0;
  for (auto _ : state) {
    RunRecord r = RunCampaignIndex(c, i++ % c.runs);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_CampaignRun, pid, "pid")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CampaignRun, lqr, "lqr")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CampaignRun, lqr_heun, "lqr", IntegratorType::kHeun)->Unit(benchmark::kMillisecond);

void BM_CampaignThreads(benchmark::State& state, const char* name) {
  const Campaign c = TenSecondCampaign(name);
  const int threads = static_cast<int>(state.range(0));
  std::vector<long> indices(static_cast<std::size_t>(8 * threads));
  std::iota(indices.begin(), indices.end(), 0L);
  for (auto _ : state) {
    auto records = RunCampaignIndices(c, indices, threads);
    benchmark::DoNotOptimize(records);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(indices.size()));
}
BENCHMARK_CAPTURE(BM_CampaignThreads, lqr, "lqr")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tiltrotor
