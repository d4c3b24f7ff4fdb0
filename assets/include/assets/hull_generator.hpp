#pragma once
// Generated hull meshes on Nasu's parametric form (Nasu 1991 section 3.2, docs/physics.md#nasu-hull; the form
// itself is hydro::NasuHullForm) and simple superstructure blocks.
//
// Every mesh is in the hull frame H (mesh_checks.hpp): origin on the centreline at midships in the design
// waterplane, x forward, y starboard, z down; keel at z = +d, deck at z = d - D. Watertight, outward-wound,
// with a row of vertices exactly on the waterline z = 0.
//
// Which form (HullForm):
//  - kNasuCalibrated (default): Nasu's trapezoidal sections from the keel line Y_bt (order r) to the deck
//  line
//    Y_dk (order n), with the deck coefficients C_bD, C_wD, C_mD SOLVED so that the form's own coefficients
//    at the draft d equal the input C_b, C_w, C_m exactly (t = d/D):
//        C_mD = (1 + (C_m - t/2)/(1 - t/2)) / 2,
//        C_wD = 2 (C_w - C_b)/t + 2 C_b - C_w,
//        C_bD = (2 C_b - C_w) + (C_w - C_b)/t.
//    (Nasu's own extrapolation, (3-2..3-4), is exact only at d = D: for his fig. 3-7 ship it misses C_m at d
//    by 1.3 %, see kNasuPaper.) When these break down (C_wD >= 0.99, keel breadth < 0, C_wb outside (0, 1))
//    the generator says so in warnings and falls back to kWallSided.
//  - kWallSided: Nasu's construction applied between the keel and the WATERLINE (depth d, so C_b, C_w, C_m
//  are
//    reproduced exactly at d by the form's identities) with vertical topsides from the waterline to the deck.
//    Always sound for 0.5 < C_m, C_w < 0.99, 0 < 2 C_b - C_w < 2 C_m - 1; outside that the form's clamps
//    (hydro::NasuHullOptions) apply and the warnings give the coefficients the mesh really has.
//  - kNasuPaper: Nasu's extrapolated deck coefficients as printed (3-2..3-4), for comparison with the paper.
//    Where it breaks down (hydro's validity flags) it falls back to kWallSided and says so.

#include <string>
#include <vector>

#include "assets/mesh.hpp"
#include "hydro/nasu_hull.hpp"

namespace assets {

enum class HullForm { kNasuCalibrated, kWallSided, kNasuPaper };

// "nasu" | "wall-sided" | "nasu-paper"; throws std::invalid_argument naming the accepted values.
HullForm parse_hull_form(const std::string& name);
const char* hull_form_name(HullForm form);

struct HullMeshOptions {
  HullForm form = HullForm::kNasuCalibrated;
  int stations = 120;  // intervals along the length (>= 8); stations cluster towards the ends (sine spacing)
  int levels_below_waterline = 4;  // vertical intervals keel -> waterline (>= 1)
  int levels_above_waterline = 2;  // vertical intervals waterline -> deck (>= 1; ignored when D == d)
};

// Options for a coarse hull for collision shapes (30 stations, 2 + 1 levels: about 840 triangles, which a
// convex decomposition handles in well under a second).
HullMeshOptions coarse_hull_options();

struct GeneratedHull {
  TriangleMesh mesh_H;                             // hull frame (see above)
  HullForm form_used = HullForm::kNasuCalibrated;  // after any fallback
  std::vector<std::string> warnings;               // breakdown and fallback, in words; empty when none
  // The trapezoid form the sections come from: to the deck (kNasuCalibrated, kNasuPaper) or to the waterline
  // (kWallSided, whose depth_m() is then d).
  hydro::NasuHullForm form;
};

// Throws std::invalid_argument naming the field for bad particulars (as hydro::NasuHullForm) or options.
GeneratedHull generate_hull(const hydro::NasuHullParticulars& particulars,
                            const HullMeshOptions& options = {});

// Preset particulars for the shapes a user expects (all Nasu forms; fore-aft symmetric, no bulb, no transom):
//   "tanker":    Matsumura's 300 x 50 x 19 m tanker, D 26 m, C_b 0.82, C_w 0.90, C_m 0.995
//   "container": a fine container ship 280 x 40 x 13 m, D 22 m, C_b 0.62, C_w 0.76, C_m 0.975
//   "ferry":     a small ferry 120 x 21 x 5.2 m, D 7.5 m (to the freeboard deck), C_b 0.55, C_w 0.78, C_m
//   0.92
// Throws std::invalid_argument for another name.
hydro::NasuHullParticulars preset_particulars(const std::string& name);
// The names preset_particulars() accepts.
std::vector<std::string> preset_names();

// One box of a superstructure in the hull frame: centre x from midships, breadth centred on y = 0 unless
// offset, floor at base_z_m (z down: the deck is at d - D), height upward. Lengths in metres.
struct BoxBlock {
  double length_m = 0;    // x extent, > 0
  double breadth_m = 0;   // y extent, > 0
  double height_m = 0;    // extent upward (towards -z), > 0
  double centre_x_m = 0;  // x of the box's centre
  double centre_y_m = 0;  // y of the box's centre
  double base_z_m = 0;    // z of the floor (the top is at base_z_m - height_m)
};
// A closed, outward-wound box mesh (12 triangles).
TriangleMesh box_mesh(const BoxBlock& box);
// A superstructure: one closed box per block (separate components, not a boolean union). Throws
// std::invalid_argument naming the block index for a non-positive size.
TriangleMesh superstructure_mesh(const std::vector<BoxBlock>& blocks);
// A simple aft deckhouse for a hull of these particulars: an accommodation block and a bridge deck above it,
// aft of midships, on the deck (z = d - D).
std::vector<BoxBlock> default_superstructure(const hydro::NasuHullParticulars& particulars);

}  // namespace assets
