#include "assets/hull_asset.hpp"

#include <stdexcept>

namespace assets {

HullAsset load_hull_asset(const std::filesystem::path& path, const ImportOptions& options,
                          const StatedParticulars& stated, double depth_m, double tolerance_extent,
                          double tolerance_hydrostatics) {
  if (!(stated.ship.length_m > 0 && stated.ship.beam_m > 0 && stated.ship.draft_m > 0))
    throw std::invalid_argument("load_hull_asset: L, B and d must be > 0 to check " + path.string());
  HullAsset out;
  out.imported = import_mesh(path, options);
  out.warnings = check_imported_extents(
      out.imported, {stated.ship.length_m, stated.ship.beam_m, depth_m, stated.ship.draft_m},
      tolerance_extent);
  out.topology = check_topology(out.imported.mesh_H);
  if (!out.topology.sound())
    out.warnings.push_back(path.string() + ": mesh topology: " + out.topology.message);
  try {
    out.hydrostatics = compute_hydrostatics(out.imported.mesh_H, 0.0, 0.0);
    out.coefficients =
        form_coefficients(*out.hydrostatics, stated.ship.length_m, stated.ship.beam_m, stated.ship.draft_m);
    for (auto& w : compare_hydrostatics(*out.hydrostatics, stated, tolerance_hydrostatics))
      out.warnings.push_back(path.string() + ": " + w);
  } catch (const std::invalid_argument& e) {
    out.warnings.push_back(path.string() + ": hydrostatics: " + e.what());
  }
  return out;
}

}  // namespace assets
