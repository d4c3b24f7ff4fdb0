// Step cost of the engine (Google Benchmark). One run prints three per-step costs of the same scenario
// (Matsumura's tanker in his canal, b/B 4.8, h/d 7.9, 8 kn, counter-rudder from y/B 0.4; 0.05 s steps of 5
// substeps, recording every 1 s):
//   full/engine      Simulation::step: hydro (sway-yaw, wall effect, roll, heave, pitch, squat) + canal
//   queries +
//                    control + events + recording, on top of the Bullet step;
//   floor/bullet     the bare Bullet step of the same world (same bodies and substeps, no callbacks' work);
//   floor/reference  one step of the reference integrator (hydro::reference_step, RK4 at 0.05 s, wall force
//   and
//                    counter-rudder included).
// Target (engine issue): full step <= 1.5 x the bare Bullet step. The ratios are printed at the end, from the
// CPU time per iteration Google Benchmark measures (CPU, not wall, time: the build machine is shared, and CPU
// time is what the step costs).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/benchmark_floor.hpp"
#include "engine/simulation.hpp"
#include "hydro/reference_integrator.hpp"

namespace {

// CPU microseconds per iteration of each benchmark, collected by the reporter for the closing ratios.
std::map<std::string, double>& results() {
  static std::map<std::string, double> r;
  return r;
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && run.iterations > 0) {
        results()[run.run_name.function_name] =
            run.GetAdjustedCPUTime() * 1e6 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

engine::ScenarioConfig scenario() {
  engine::ScenarioConfig c;
  c.ship.rudder_actuator.ideal = true;
  c.canal.length_m = 200000;  // long enough that no benchmark run reaches the end
  c.canal.width_m = 240;
  c.canal.depth_m = 150;
  c.initial.station_m = 400;
  c.initial.offset_m = 0.4 * 50;
  c.control.mode = engine::ControlMode::counter_rudder;
  c.run.duration_s = 1e9;
  c.run.time_step_s = 0.05;
  c.run.substeps = 5;
  c.recorder.output_interval_s = 1.0;
  return c;
}

void BM_FullStep(benchmark::State& state) {
  auto simulation = std::make_unique<engine::Simulation>(scenario());
  for (auto _ : state) {
    if (simulation->stopped()) {
      state.PauseTiming();
      simulation = std::make_unique<engine::Simulation>(scenario());
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(simulation->step());
  }
}

void BM_BareBulletStep(benchmark::State& state) {
  engine::Simulation simulation(scenario());
  for (auto _ : state) engine::benchmark_floor_step(simulation);
  benchmark::DoNotOptimize(simulation.time_s());
}

void BM_ReferenceStep(benchmark::State& state) {
  const hydro::ReferenceModel model(hydro::ReferenceModelSettings{},
                                    engine::ScenarioConfig{}.initial.speed_m_s);
  hydro::SteeringSettings steering;
  steering.mode = hydro::SteeringMode::kCounterRudder;
  steering.max_rudder_rad = hydro::deg_to_rad(35.0);
  hydro::ReferenceState start;
  start.y_m = 0.4 * 50;
  start.surge_m_s = model.speed_m_s();
  hydro::ReferenceState s = start;
  for (auto _ : state) {
    const hydro::WallForce wall = model.wall_force(s);
    const double rudder = hydro::steering_rudder_rad(model, steering, s, wall, start.y_m);
    s = hydro::reference_step(model, s, rudder, wall, 0.05, hydro::IntegrationScheme::kRk4);
    benchmark::DoNotOptimize(s);
  }
}

BENCHMARK(BM_FullStep)->Name("full/engine")->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_BareBulletStep)->Name("floor/bullet")->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_ReferenceStep)->Name("floor/reference")->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const auto& r = results();
  if (r.count("full/engine") && r.count("floor/bullet") && r.count("floor/reference")) {
    const double full = r.at("full/engine"), bullet = r.at("floor/bullet"),
                 reference = r.at("floor/reference");
    std::printf(
        "\nCPU time per 0.05 s step (5 substeps): full %.3f us, bare Bullet %.3f us, reference integrator "
        "%.3f us\n",
        full, bullet, reference);
    std::printf("full / bare Bullet = %.2f (target <= 1.50)%s\n", full / bullet,
                full / bullet <= 1.5 ? "" : "  MISSED");
    std::printf("full / reference   = %.1f\n", full / reference);
  }
  return 0;
}
