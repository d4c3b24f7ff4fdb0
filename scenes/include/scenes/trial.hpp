#pragma once
// The scene changes shared by the standard manoeuvring trials (shipsim trial) and their benchmark
// (bench_trial).

#include <string>
#include <vector>

#include "scenes/document.hpp"
#include "scenes/scene.hpp"

namespace scenes {

// Overrides that put the scene's ship in deep open water (unless keep_canal), straight ahead at the canal
// axis heading, on the Bullet engine, with every stop condition but time off and a sample every time step.
// `origin` names the caller in messages.
std::vector<Override> trial_overrides(const Scene& scene, bool keep_canal, double duration_s,
                                      const std::string& origin = "trial");

}  // namespace scenes
