// The full navigable-width sweep (scenes/navigable_width.sweep.yaml, 819 cases: Matsumura 1977 sections 4-2
// and 4-3) on the Bullet engine with 2 worker threads, against the floor of the same cases on the reference
// integrator in the same run. Reports cases per second and the ratio. Target: the whole study in < 60 s on
// 2 cores.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "scenes/sweep.hpp"

namespace {

double sweep_seconds(const scenes::SweepSpec& spec, const std::filesystem::path& out, int jobs,
                     std::size_t& cases) {
  std::filesystem::remove_all(out);
  scenes::SweepOptions options;
  options.jobs = jobs;
  options.quiet = true;
  const auto start = std::chrono::steady_clock::now();
  const auto stats = scenes::run_sweep(spec, out, options);
  cases = stats.ran;
  if (stats.failed + stats.invalid > 0) throw std::runtime_error("sweep cases failed or were invalid");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_NavigableWidthSweep(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const auto spec =
      scenes::load_sweep(std::filesystem::path(SHIPSIM_SOURCE_DIR) / "scenes/navigable_width.sweep.yaml");
  scenes::SweepSpec reference = spec;
  reference.axes.push_back({"run.engine", {"reference"}});  // the same cases, the reference integrator
  const auto dir = std::filesystem::temp_directory_path() / "shipsim_bench_sweep";
  double bullet_s = 0, reference_s = 0;
  std::size_t cases = 0, reference_cases = 0;
  for (auto _ : state) {
    bullet_s = sweep_seconds(spec, dir / "bullet", jobs, cases);
    reference_s = sweep_seconds(reference, dir / "reference", jobs, reference_cases);
    state.SetIterationTime(bullet_s);
  }
  std::filesystem::remove_all(dir);
  state.counters["cases"] = static_cast<double>(cases);
  state.counters["bullet_s"] = bullet_s;
  state.counters["bullet_cases_per_s"] = static_cast<double>(cases) / bullet_s;
  state.counters["reference_s"] = reference_s;
  state.counters["reference_cases_per_s"] = static_cast<double>(reference_cases) / reference_s;
  state.counters["ratio_bullet_over_reference"] = bullet_s / reference_s;
}

BENCHMARK(BM_NavigableWidthSweep)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
