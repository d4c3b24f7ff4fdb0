#pragma once
// Hydrostatics of a closed, outward-wound triangle mesh cut by a horizontal waterplane.
//
// Frame: any frame with z DOWN (the hull frame H of mesh_checks.hpp, or the body frame); the water fills
// z >= waterplane_z_m. Every quantity comes from surface integrals over the wetted triangles only (the
// divergence theorem with fields that vanish on the waterplane), so no waterplane polygon has to be built and
// the results are exact for the polyhedron (edge-midpoint quadrature, exact for the quadratic integrands).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "assets/mesh.hpp"
#include "hydro/particulars.hpp"

namespace assets {

struct Hydrostatics {
  double waterplane_z_m = 0;                                       // the cut, in the mesh frame (z down)
  double keel_z_m = 0;                                             // deepest vertex (max z)
  double draft_m = 0;                                              // keel_z - waterplane_z
  double volume_m3 = 0;                                            // displaced volume
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();  // B in the mesh frame
  double lcb_m = 0;               // x of B (forward of the mesh origin; midships in the hull frame)
  double kb_m = 0;                // keel_z - z_B: height of B above the keel
  double waterplane_area_m2 = 0;  // A_w
  Eigen::Vector2d centre_of_flotation_m = Eigen::Vector2d::Zero();  // (x, y) of the waterplane centroid F
  double inertia_transverse_m4 = 0;    // I_T: second moment of A_w about the fore-aft axis through F
  double inertia_longitudinal_m4 = 0;  // I_L: about the athwartships axis through F
  double bm_transverse_m = 0;          // BM = I_T / V
  double bm_longitudinal_m = 0;        // BM_L = I_L / V
  double km_transverse_m = 0;          // KM = KB + BM
  double section_x_m = 0;              // where the section below was cut
  double section_area_m2 = 0;          // immersed area of the cross-section x = section_x
  double waterline_length_m = 0;       // x extent of the waterline (where the mesh crosses the waterplane)
  double waterline_breadth_m = 0;      // y extent of the waterline
};

// The mesh must be closed and wound outward (check_topology().sound()); the result is meaningless otherwise.
// Throws std::invalid_argument for an empty mesh or a cut that leaves nothing immersed.
Hydrostatics compute_hydrostatics(const TriangleMesh& mesh, double waterplane_z_m = 0.0,
                                  double section_x_m = 0.0);

// Form coefficients of a result against reference dimensions (m): C_b = V/(L B d), C_w = A_w/(L B),
// C_m = A_x/(B d), C_p = C_b / C_m.
struct FormCoefficients {
  double block = 0;
  double waterplane = 0;
  double midship = 0;
  double prismatic = 0;
};
FormCoefficients form_coefficients(const Hydrostatics& h, double length_m, double breadth_m, double draft_m);

// The particulars a scene states for a hull: the ship's (length, beam, draft and the coefficients; any
// coefficient <= 0 is not checked, the depth is not read here) and the centre of buoyancy.
struct StatedParticulars {
  hydro::ShipParticulars ship;
  double kb_m = 0;   // 0: not stated
  double lcb_m = 0;  // checked only when lcb_stated
  bool lcb_stated = false;
};
// One warning per quantity whose mesh value differs from the stated one by more than tolerance (relative; LCB
// against tolerance x L). Empty when all agree.
std::vector<std::string> compare_hydrostatics(const Hydrostatics& h, const StatedParticulars& stated,
                                              double tolerance = 0.02);

// A human-readable block of the hydrostatics (one quantity a line, units named).
std::string describe(const Hydrostatics& h, const FormCoefficients& c);

}  // namespace assets
