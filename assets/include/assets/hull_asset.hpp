#pragma once
// One call for a scene's hull mesh file: import it into the hull frame, check it (watertight, normals,
// bounding box against the particulars) and compute its hydrostatics at the draft, with every disagreement as
// a warning.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/hydrostatics.hpp"
#include "assets/mesh_checks.hpp"
#include "assets/mesh_io.hpp"

namespace assets {

struct HullAsset {
  ImportedMesh imported;    // mesh_H in the hull frame
  TopologyReport topology;  // of the welded mesh
  std::optional<Hydrostatics>
      hydrostatics;                   // at the hull frame's waterplane z = 0; empty when nothing floats
  FormCoefficients coefficients;      // against the stated L, B, d
  std::vector<std::string> warnings;  // extents (beyond tolerance_extent), topology, hydrostatics
};

// stated: L, B, d (> 0) and whichever coefficients the scene gives; depth_m (0: unknown) for the extents.
// Throws MeshFileError (file problems) or std::invalid_argument (L, B or d not > 0). Warnings never throw:
// the caller decides whether a warning stops the run.
HullAsset load_hull_asset(const std::filesystem::path& path, const ImportOptions& options,
                          const StatedParticulars& stated, double depth_m = 0.0,
                          double tolerance_extent = 0.05, double tolerance_hydrostatics = 0.02);

}  // namespace assets
