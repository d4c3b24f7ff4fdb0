#pragma once
// Not product API: the speed floor of bench/bench_step.cpp (README, "Tests, benchmarks, fuzzing").

#include "engine/simulation.hpp"

namespace engine {

// Advances the simulation's Bullet world one time step (the same substeps) with no hydro, canal query,
// control or recording; the ship coasts weightless. Leaves the simulation unusable for a physical run.
void benchmark_floor_step(Simulation& simulation);

}  // namespace engine
