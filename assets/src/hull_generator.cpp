#include "assets/hull_generator.hpp"

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/format.hpp"
#include "common/math.hpp"

namespace assets {

namespace {

using common::kPi;

std::string fmt(double value) { return common::format_g(value, 4); }

// The calibrated deck coefficients (see hull_generator.hpp), or the reason they do not exist.
struct DeckCoefficients {
  double block = 0, waterplane = 0, midship = 0;
};
std::optional<DeckCoefficients> calibrated_deck_coefficients(const hydro::NasuHullParticulars& p,
                                                             const hydro::NasuHullOptions& limits,
                                                             std::string& why) {
  const double t = p.draft_m / p.depth_m;
  const double cb = p.block_coefficient, cw = p.waterplane_coefficient, cm = p.midship_coefficient;
  const double keel_ratio = (cm - 0.5 * t) / (1.0 - 0.5 * t);  // B_bt / B = 2 C_mD - 1
  DeckCoefficients c;
  c.midship = 0.5 * (1.0 + keel_ratio);
  c.waterplane = 2.0 * (cw - cb) / t + 2.0 * cb - cw;
  c.block = (2.0 * cb - cw) + (cw - cb) / t;
  const double bottom = keel_ratio > 0 ? (2.0 * cb - cw) / keel_ratio : 0.0;  // C_wb
  std::ostringstream reason;
  if (c.waterplane >= limits.max_deck_waterplane_coefficient)
    reason << "the deck waterplane coefficient C_wD = " << fmt(c.waterplane) << " needed to reach C_w "
           << fmt(cw) << " and C_b " << fmt(cb) << " at d/D = " << fmt(t) << " is not below "
           << limits.max_deck_waterplane_coefficient << " (no finite deck-line order n)";
  else if (keel_ratio <= 0.01)
    reason << "the keel breadth B_bt = " << fmt(keel_ratio) << " B needed for C_m " << fmt(cm)
           << " at d/D = " << fmt(t) << " is not positive";
  else if (bottom <= limits.min_bottom_coefficient || bottom >= limits.max_bottom_coefficient)
    reason << "the keel-line coefficient C_wb = " << fmt(bottom) << " is outside ("
           << limits.min_bottom_coefficient << ", " << limits.max_bottom_coefficient << ")";
  else if (c.block <= 0 || c.block > 1)
    reason << "the deck block coefficient C_bD = " << fmt(c.block) << " is outside (0, 1]";
  why = reason.str();
  if (!why.empty()) return std::nullopt;
  return c;
}

hydro::NasuHullForm wall_sided_form(const hydro::NasuHullParticulars& p, std::vector<std::string>& warnings) {
  // Nasu's identities at depth d reproduce C_b, C_w, C_m at d: build the trapezoid keel -> waterline.
  const hydro::NasuHullForm form =
      hydro::NasuHullForm::from_deck_coefficients(p.length_pp_m, p.breadth_m, p.draft_m, p.block_coefficient,
                                                  p.waterplane_coefficient, p.midship_coefficient);
  if (!form.validity().ok())
    warnings.push_back(
        "wall-sided form: the coefficients at the draft are outside the trapezoid family (" +
        form.validity().message +
        "); clamped, so the mesh's C_b, C_w, C_m differ from the input (see its hydrostatics)");
  return form;
}

}  // namespace

HullForm parse_hull_form(const std::string& name) {
  if (name == "nasu") return HullForm::kNasuCalibrated;
  if (name == "wall-sided") return HullForm::kWallSided;
  if (name == "nasu-paper") return HullForm::kNasuPaper;
  throw std::invalid_argument("unknown hull form '" + name + "' (expected nasu, wall-sided or nasu-paper)");
}

const char* hull_form_name(HullForm form) {
  switch (form) {
    case HullForm::kNasuCalibrated:
      return "nasu";
    case HullForm::kWallSided:
      return "wall-sided";
    case HullForm::kNasuPaper:
      return "nasu-paper";
  }
  return "?";
}

HullMeshOptions coarse_hull_options() {
  HullMeshOptions options;
  options.stations = 30;
  options.levels_below_waterline = 2;
  options.levels_above_waterline = 1;
  return options;
}

GeneratedHull generate_hull(const hydro::NasuHullParticulars& p, const HullMeshOptions& options) {
  if (options.stations < 8)
    throw std::invalid_argument("hull mesh: stations must be >= 8, got " + std::to_string(options.stations));
  if (options.levels_below_waterline < 1 || options.levels_above_waterline < 1)
    throw std::invalid_argument("hull mesh: levels_below_waterline and levels_above_waterline must be >= 1");
  // Validates the particulars (throws naming the field).
  const hydro::NasuHullForm paper = hydro::NasuHullForm::from_particulars(p);

  std::vector<std::string> warnings;
  HullForm used = options.form;
  std::optional<hydro::NasuHullForm> form;
  if (options.form == HullForm::kNasuCalibrated) {
    std::string why;
    const hydro::NasuHullOptions limits;
    if (const auto c = calibrated_deck_coefficients(p, limits, why)) {
      form = hydro::NasuHullForm::from_deck_coefficients(p.length_pp_m, p.breadth_m, p.depth_m, c->block,
                                                         c->waterplane, c->midship);
      if (!form->validity().ok()) {
        why = form->validity().message;
        form.reset();
      }
    }
    if (!form) {
      warnings.push_back(
          "Nasu form breaks down: " + why +
          "; falling back to the wall-sided form (trapezoid sections to the waterline, vertical "
          "topsides), which keeps C_b, C_w, C_m at the draft");
      used = HullForm::kWallSided;
    }
  } else if (options.form == HullForm::kNasuPaper) {
    if (paper.validity().ok()) {
      form = paper;
    } else {
      warnings.push_back("Nasu form (paper coefficients) breaks down: " + paper.validity().message +
                         "; falling back to the wall-sided form");
      used = HullForm::kWallSided;
    }
  }
  if (!form) form = wall_sided_form(p, warnings);

  const double length = p.length_pp_m, draft = p.draft_m, depth = p.depth_m;
  const bool wall_sided = used == HullForm::kWallSided;
  const auto half_breadth = [&](double x_m, double height_m) {
    return form->half_breadth(x_m, wall_sided ? std::min(height_m, draft) : height_m);
  };

  // Stations: an even number of intervals (so one station sits at midships), sine-clustered at the ends.
  const int n_st = options.stations + (options.stations % 2);
  std::vector<double> x(n_st + 1);
  for (int i = 0; i < n_st / 2; ++i) {
    x[n_st - i] = 0.5 * length * std::sin(0.5 * kPi * (1.0 - 2.0 * i / n_st));
    x[i] = -x[n_st - i];  // exactly symmetric: LCB = 0 to rounding
  }
  x.front() = -0.5 * length;
  x[n_st / 2] = 0.0;
  x.back() = 0.5 * length;
  // Levels: heights above the keel, with one exactly at the waterline.
  const int below = options.levels_below_waterline;
  const int above = depth > draft ? options.levels_above_waterline : 0;
  std::vector<double> height;
  for (int j = 0; j <= below; ++j) height.push_back(draft * j / below);
  for (int j = 1; j <= above; ++j) height.push_back(draft + (depth - draft) * j / above);
  const int n_lv = static_cast<int>(height.size()) - 1;

  // Vertices: per station and level a starboard and a port vertex, or one on the centreline where the
  // half-breadth vanishes (the ends; a sharp keel), so the mesh closes without slivers.
  TriangleMesh mesh;
  const double tiny = 1e-9 * p.breadth_m;
  std::vector<bool> on_centreline;
  std::vector<std::array<std::uint32_t, 2>> index((n_st + 1) * (n_lv + 1));  // [stbd, port]
  for (int i = 0; i <= n_st; ++i) {
    for (int j = 0; j <= n_lv; ++j) {
      const double y = half_breadth(x[i], height[j]);
      const double z = draft - height[j];  // hull frame: z down, waterline z = 0
      auto& id = index[i * (n_lv + 1) + j];
      id[0] = static_cast<std::uint32_t>(mesh.vertices_m.size());
      if (y <= tiny) {
        mesh.vertices_m.emplace_back(x[i], 0.0, j == below ? 0.0 : z);
        on_centreline.push_back(true);
        id[1] = id[0];
      } else {
        mesh.vertices_m.emplace_back(x[i], y, j == below ? 0.0 : z);
        mesh.vertices_m.emplace_back(x[i], -y, j == below ? 0.0 : z);
        on_centreline.insert(on_centreline.end(), {false, false});
        id[1] = id[0] + 1;
      }
    }
  }
  const auto vid = [&](int i, int j, int side) { return index[i * (n_lv + 1) + j][side]; };
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) return;  // a collapsed corner
    // A side triangle wholly on the centreplane (sharp keel meeting the stem) has a mirror twin of opposite
    // winding from the other side: both would form a zero-thickness fin, so neither is emitted.
    if (on_centreline[a] && on_centreline[b] && on_centreline[c]) return;
    mesh.triangles.push_back({a, b, c});
  };
  for (int i = 0; i < n_st; ++i) {
    // Sides: starboard faces +y, port (mirrored) faces -y.
    for (int j = 0; j < n_lv; ++j) {
      // The quad's diagonal mirrors about midships (a-c aft, b-d forward), so the mesh is fore-aft symmetric.
      const auto a = vid(i, j, 0), b = vid(i + 1, j, 0), c = vid(i + 1, j + 1, 0), d = vid(i, j + 1, 0);
      const auto ap = vid(i, j, 1), bp = vid(i + 1, j, 1), cp = vid(i + 1, j + 1, 1), dp = vid(i, j + 1, 1);
      if (i < n_st / 2) {
        add(a, b, c);
        add(a, c, d);
        add(ap, cp, bp);
        add(ap, dp, cp);
      } else {
        add(a, b, d);
        add(b, c, d);
        add(ap, dp, bp);
        add(bp, dp, cp);
      }
    }
    // Deck (faces -z, up) and flat bottom (faces +z, down).
    const auto s0 = vid(i, n_lv, 0), s1 = vid(i + 1, n_lv, 0), p1 = vid(i + 1, n_lv, 1), p0 = vid(i, n_lv, 1);
    add(s0, s1, p1);
    add(s0, p1, p0);
    const auto k0 = vid(i, 0, 0), k1 = vid(i + 1, 0, 0), q1 = vid(i + 1, 0, 1), q0 = vid(i, 0, 1);
    add(k0, q1, k1);
    add(k0, q0, q1);
  }

  return GeneratedHull{std::move(mesh), used, std::move(warnings), *form};
}

hydro::NasuHullParticulars preset_particulars(const std::string& name) {
  hydro::NasuHullParticulars p;
  if (name == "tanker") {
    // Matsumura (1977): L 300, B 50, d 19 m. D and the coefficients are our choice for a full VLCC-like
    // tanker without a bulb: C_b 0.82 (tankers 0.80-0.83), C_w 0.90, C_m 0.995, freeboard 7 m.
    p = {300.0, 50.0, 26.0, 19.0, 0.82, 0.90, 0.995};
  } else if (name == "container") {
    p = {280.0, 40.0, 22.0, 13.0, 0.62, 0.76, 0.975};
  } else if (name == "ferry") {
    p = {120.0, 21.0, 7.5, 5.2, 0.55, 0.78, 0.92};
  } else {
    throw std::invalid_argument("unknown hull preset '" + name + "' (expected tanker, container or ferry)");
  }
  return p;
}

std::vector<std::string> preset_names() { return {"tanker", "container", "ferry"}; }

TriangleMesh box_mesh(const BoxBlock& box) {
  TriangleMesh mesh;
  const double x0 = box.centre_x_m - 0.5 * box.length_m, x1 = box.centre_x_m + 0.5 * box.length_m;
  const double y0 = box.centre_y_m - 0.5 * box.breadth_m, y1 = box.centre_y_m + 0.5 * box.breadth_m;
  const double z0 = box.base_z_m - box.height_m, z1 = box.base_z_m;
  for (int k = 0; k < 8; ++k) mesh.vertices_m.emplace_back(k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0);
  // Faces as outward-wound quads (corner indices: bit 0 x, bit 1 y, bit 2 z).
  const std::array<std::array<std::uint32_t, 4>, 6> faces{{
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z (top, z0)
      {4, 5, 7, 6},  // +z (floor, z1)
  }};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

TriangleMesh superstructure_mesh(const std::vector<BoxBlock>& blocks) {
  TriangleMesh mesh;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto& b = blocks[i];
    if (!(b.length_m > 0 && b.breadth_m > 0 && b.height_m > 0))
      throw std::invalid_argument("superstructure block " + std::to_string(i) +
                                  ": length_m, breadth_m and height_m must be > 0");
    const TriangleMesh box = box_mesh(b);
    const auto base = static_cast<std::uint32_t>(mesh.vertices_m.size());
    mesh.vertices_m.insert(mesh.vertices_m.end(), box.vertices_m.begin(), box.vertices_m.end());
    for (const auto& t : box.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return mesh;
}

std::vector<BoxBlock> default_superstructure(const hydro::NasuHullParticulars& p) {
  const double deck_z = p.draft_m - p.depth_m;
  const double tier_m = 2.8;  // one deck of accommodation
  // Accommodation (4 tiers) aft, a wider bridge deck on it, a funnel behind.
  const BoxBlock house{
      0.10 * p.length_pp_m, 0.60 * p.breadth_m, 4 * tier_m, -0.36 * p.length_pp_m, 0.0, deck_z};
  const BoxBlock bridge{0.05 * p.length_pp_m,   0.80 * p.breadth_m, tier_m, -0.335 * p.length_pp_m, 0.0,
                        deck_z - house.height_m};
  const BoxBlock funnel{
      0.03 * p.length_pp_m, 0.12 * p.breadth_m, 6 * tier_m, -0.43 * p.length_pp_m, 0.0, deck_z};
  return {house, bridge, funnel};
}

}  // namespace assets
