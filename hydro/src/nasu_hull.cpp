#include "hydro/nasu_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/format.hpp"
#include "hydro/units.hpp"

namespace hydro {
namespace {

// Formats a double for messages with 4 significant digits.
std::string fmt(double value) { return common::format_g(value, 4); }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("Nasu hull form: " + message);
}

void require_positive(const char* name, double value) {
  require(value > 0 && std::isfinite(value), std::string(name) + " must be > 0, got " + fmt(value));
}

void require_coefficient(const char* name, double value) {
  require(value > 0 && value <= 1, std::string(name) + " must be in (0, 1], got " + fmt(value));
}

// x^e for x in [0, 1], e > 0, with 0^e = 0.
double power01(double x, double e) { return x <= 0 ? 0.0 : std::pow(x, e); }

// Gauss-Legendre nodes and weights on [0, 1] (Newton iteration on P_N; Numerical Recipes' gauleg).
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

GaussRule gauss_legendre_01(int count) {
  GaussRule rule;
  rule.nodes.resize(count);
  rule.weights.resize(count);
  const int half = (count + 1) / 2;
  for (int i = 0; i < half; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (count + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= count; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      derivative = count * (z * p1 - p2) / (z * z - 1.0);
      const double step = p1 / derivative;
      z -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const double weight = 2.0 / ((1.0 - z * z) * derivative * derivative);
    // Map [-1, 1] -> [0, 1].
    rule.nodes[i] = 0.5 * (1.0 - z);
    rule.nodes[count - 1 - i] = 0.5 * (1.0 + z);
    rule.weights[i] = 0.5 * weight;
    rule.weights[count - 1 - i] = 0.5 * weight;
  }
  return rule;
}

}  // namespace

NasuHullForm NasuHullForm::from_particulars(const NasuHullParticulars& p, const NasuHullOptions& options) {
  require_positive("length_pp_m", p.length_pp_m);
  require_positive("breadth_m", p.breadth_m);
  require_positive("depth_m", p.depth_m);
  require_positive("draft_m", p.draft_m);
  require(p.draft_m <= p.depth_m,
          "draft_m must be <= depth_m, got d = " + fmt(p.draft_m) + " > D = " + fmt(p.depth_m));
  require_coefficient("block_coefficient", p.block_coefficient);
  require_coefficient("waterplane_coefficient", p.waterplane_coefficient);
  require_coefficient("midship_coefficient", p.midship_coefficient);
  require(p.waterplane_coefficient >= p.block_coefficient,
          "waterplane_coefficient must be >= block_coefficient, got C_w = " + fmt(p.waterplane_coefficient) +
              " < C_b = " + fmt(p.block_coefficient));

  // Coefficients at the deck (Nasu 1991, eqs. 3-2..3-4).
  const double c_vp = p.block_coefficient / p.waterplane_coefficient;
  const double exponent = 1.0 / c_vp - 1.0;
  const double growth = std::pow(p.depth_m / p.draft_m, exponent);
  const double c_bd = p.block_coefficient * growth;
  const double c_wd = p.waterplane_coefficient * growth;
  const double c_md = 1.0 - p.draft_m * (1.0 - p.midship_coefficient) / p.depth_m;

  NasuHullForm form = build(p.length_pp_m, p.breadth_m, p.depth_m, c_bd, c_wd, c_md, options);
  form.c_vp_ = c_vp;
  form.p_ = exponent;
  return form;
}

NasuHullForm NasuHullForm::from_deck_coefficients(double length_pp_m, double breadth_m, double depth_m,
                                                  double block_coefficient_deck,
                                                  double waterplane_coefficient_deck,
                                                  double midship_coefficient_deck,
                                                  const NasuHullOptions& options) {
  require_positive("length_pp_m", length_pp_m);
  require_positive("breadth_m", breadth_m);
  require_positive("depth_m", depth_m);
  // C_wD may come in >= 1 (the fallback handles it); C_bD and C_mD must still be proper coefficients.
  require_coefficient("block_coefficient_deck", block_coefficient_deck);
  require_positive("waterplane_coefficient_deck", waterplane_coefficient_deck);
  require_coefficient("midship_coefficient_deck", midship_coefficient_deck);
  return build(length_pp_m, breadth_m, depth_m, block_coefficient_deck, waterplane_coefficient_deck,
               midship_coefficient_deck, options);
}

NasuHullForm NasuHullForm::build(double length_m, double breadth_m, double depth_m, double c_bd,
                                 double c_wd_raw, double c_md_raw, const NasuHullOptions& options) {
  require(options.max_deck_waterplane_coefficient > 0 && options.max_deck_waterplane_coefficient < 1,
          "options.max_deck_waterplane_coefficient must be in (0, 1)");
  require(options.min_midship_coefficient >= 0.5 && options.min_midship_coefficient < 1,
          "options.min_midship_coefficient must be in [0.5, 1)");
  require(options.min_bottom_coefficient > 0 &&
              options.min_bottom_coefficient < options.max_bottom_coefficient &&
              options.max_bottom_coefficient < 1,
          "options: need 0 < min_bottom_coefficient < max_bottom_coefficient < 1");

  NasuHullForm form;
  form.length_m_ = length_m;
  form.breadth_m_ = breadth_m;
  form.depth_m_ = depth_m;
  form.c_bd_ = c_bd;
  form.c_wd_raw_ = c_wd_raw;
  form.c_md_raw_ = c_md_raw;
  std::string& message = form.validity_.message;
  auto note = [&message](const std::string& text) { message += (message.empty() ? "" : "; ") + text; };

  // Deck waterplane: n = 1/(1 - C_wD) - 1 needs C_wD < 1 (eq. 3-5).
  form.c_wd_ = c_wd_raw;
  if (c_wd_raw >= options.max_deck_waterplane_coefficient) {
    form.c_wd_ = options.max_deck_waterplane_coefficient;
    form.validity_.deck_waterplane_clamped = true;
    note("C_wD = " + fmt(c_wd_raw) + (c_wd_raw >= 1 ? " >= 1" : " >= the limit") +
         ": the deck waterplane extrapolation breaks down, clamped to " + fmt(form.c_wd_));
  }
  // Keel flat: B_bt = B (2 C_mD - 1) needs C_mD >= 1/2.
  form.c_md_ = c_md_raw;
  if (c_md_raw < options.min_midship_coefficient) {
    form.c_md_ = options.min_midship_coefficient;
    form.validity_.keel_breadth_clamped = true;
    note("C_mD = " + fmt(c_md_raw) + " gives B_bt = " + fmt(breadth_m * (2 * c_md_raw - 1)) +
         " m (< 0 or below the limit), clamped to C_mD = " + fmt(form.c_md_));
  }
  form.b_bt_ = breadth_m * (2.0 * form.c_md_ - 1.0);
  form.n_ = 1.0 / (1.0 - form.c_wd_) - 1.0;

  // Bottom: C_wb = (2 C_bD - C_wD)/(2 C_mD - 1) must lie in (0, 1) for a positive finite r (eq. 3-6).
  const double keel_fraction = 2.0 * form.c_md_ - 1.0;
  if (keel_fraction <= 1e-12) {
    // A knife-edge keel: the bottom has no area and its shape does not matter; C_wb is undefined.
    form.c_wb_raw_ = 0.0;
    form.c_wb_ = 0.5;
    form.b_bt_ = 0.0;
  } else {
    form.c_wb_raw_ = (2.0 * c_bd - form.c_wd_) / keel_fraction;
    form.c_wb_ = std::clamp(form.c_wb_raw_, options.min_bottom_coefficient, options.max_bottom_coefficient);
    if (form.c_wb_ != form.c_wb_raw_) {
      form.validity_.bottom_coefficient_clamped = true;
      note("C_wb = " + fmt(form.c_wb_raw_) +
           (form.c_wb_raw_ <= 0 ? " <= 0" : (form.c_wb_raw_ >= 1 ? " >= 1" : " outside the limits")) +
           ": no positive finite bottom exponent r, clamped to " + fmt(form.c_wb_));
    }
  }
  form.r_ = 1.0 / (1.0 - form.c_wb_) - 1.0;
  return form;
}

double NasuHullForm::half_breadth_at_deck(double x_m) const {
  const double s = 2.0 * std::abs(x_m) / length_m_;
  if (s >= 1.0) return 0.0;
  return 0.5 * breadth_m_ * (1.0 - power01(s, n_));
}

double NasuHullForm::half_breadth_at_keel(double x_m) const {
  const double s = 2.0 * std::abs(x_m) / length_m_;
  if (s >= 1.0) return 0.0;
  return 0.5 * b_bt_ * (1.0 - power01(s, r_));
}

double NasuHullForm::half_breadth_below_deck(double x_m, double depth_below_deck_m) const {
  const double zeta = std::clamp(depth_below_deck_m / depth_m_, 0.0, 1.0);
  const double deck = half_breadth_at_deck(x_m);
  return deck + (half_breadth_at_keel(x_m) - deck) * zeta;
}

double NasuHullForm::half_breadth(double x_m, double height_above_keel_m) const {
  return half_breadth_below_deck(x_m, depth_m_ - height_above_keel_m);
}

double NasuHullForm::volume_to_deck_m3() const {
  // V = (D L / 2) {B n/(n+1) + B_bt r/(r+1)} = C_bD L B D when nothing was clamped.
  return 0.5 * depth_m_ * length_m_ * (breadth_m_ * c_wd_ + b_bt_ * c_wb_);
}

NasuShellProperties nasu_thin_shell(const NasuHullForm& form) {
  const double length = form.length_pp_m();
  const double breadth = form.breadth_m();
  const double depth = form.depth_m();
  const double b_bt = form.keel_breadth_m();
  const double n = form.deck_exponent_n();
  const double r = form.bottom_exponent_r();

  // Side shell f(X, Z) = Y_dk + (Y_bt - Y_dk) Z/D; with x = 2X/L, zeta = Z/D (eqs. 3-8, 3-9):
  //   df/dX = -(1 - zeta)(n B/L) x^(n-1) - zeta (r B_bt/L) x^(r-1),  df/dZ = (Y_bt - Y_dk)/D.
  // x^(r-1) is singular at midships for r < 1 (and x^(n-1) for n < 1): substitute x = t^m, dx = m t^(m-1) dt,
  // which turns x^(e-1) dx into m t^(m e - 1) dt, smooth once m e >= 2. m is capped at 4 so the rest of the
  // range stays resolved; below e = 1/4 the remaining t^(4e-1) singularity is weak and still integrable.
  const double smallest_exponent = std::min({n, r, 2.0});
  const double m = std::clamp(2.0 / smallest_exponent, 1.0, 4.0);
  // Composite Gauss-Legendre: panels in t (fine enough for the steep bow of a full deck, n ~ 100), and one
  // 20-point rule across the depth (the integrand is smooth in zeta).
  constexpr int kPanels = 256;
  const GaussRule rule_t = gauss_legendre_01(8);
  const GaussRule rule_z = gauss_legendre_01(20);

  double area_unit = 0;     // integral of g over the unit square
  double inertia_unit = 0;  // integral of g (Z^2 + Y^2)
  for (int panel = 0; panel < kPanels; ++panel) {
    for (std::size_t i = 0; i < rule_t.nodes.size(); ++i) {
      const double t = (panel + rule_t.nodes[i]) / kPanels;
      const double dt = rule_t.weights[i] / kPanels;
      const double x = std::pow(t, m);
      const double jacobian = m * std::pow(t, m - 1.0);  // dx/dt
      const double xn = power01(x, n);
      const double xr = power01(x, r);
      // x^(e-1) * dx/dt = m t^(m e - 1), evaluated without forming the singular factor.
      const double deck_slope_term = (n * breadth / length) * m * std::pow(t, m * n - 1.0);
      const double keel_slope_term = (r * b_bt / length) * m * std::pow(t, m * r - 1.0);
      const double y_dk = 0.5 * breadth * (1.0 - xn);
      const double y_bt = 0.5 * b_bt * (1.0 - xr);
      const double df_dz = (y_bt - y_dk) / depth;
      for (std::size_t k = 0; k < rule_z.nodes.size(); ++k) {
        const double zeta = rule_z.nodes[k];
        // (df/dX) (dx/dt), the slope already carrying the Jacobian, and the other terms times the Jacobian.
        const double slope_dt = (1.0 - zeta) * deck_slope_term + zeta * keel_slope_term;
        const double g_dt = std::sqrt(jacobian * jacobian * (1.0 + df_dz * df_dz) + slope_dt * slope_dt);
        const double z_m = zeta * depth;
        const double y_m = y_dk + (y_bt - y_dk) * zeta;
        const double w = dt * rule_z.weights[k];
        area_unit += w * g_dt;
        inertia_unit += w * g_dt * (z_m * z_m + y_m * y_m);
      }
    }
  }

  NasuShellProperties shell;
  // Four quarters (port/starboard, fore/aft); dX dZ = (L/2) D dx dzeta.
  const double scale = 4.0 * 0.5 * length * depth;
  shell.side_area_m2 = scale * area_unit;
  shell.side_inertia_m4 = scale * inertia_unit;
  // Deck and bottom in closed form (Nasu 1991, section 3.2.2 (2), (3)).
  auto plate_inertia = [length](double width, double e) {
    return length * width * width * width / 4.0 *
           (e / (e + 1.0) - 2.0 * e / (2.0 * e + 1.0) + e / (3.0 * e + 1.0));
  };
  shell.deck_area_m2 = form.waterplane_coefficient_deck() * length * breadth;
  shell.bottom_area_m2 = form.bottom_coefficient() * length * b_bt;
  shell.deck_inertia_m4 = plate_inertia(breadth, n);
  shell.bottom_inertia_m4 = plate_inertia(b_bt, r);
  shell.total_area_m2 = shell.side_area_m2 + shell.deck_area_m2 + shell.bottom_area_m2;
  shell.inertia_deck_axis_m4 = shell.side_inertia_m4 + shell.deck_inertia_m4 + shell.bottom_inertia_m4 +
                               depth * depth * shell.bottom_area_m2;
  // Nasu places the side shell's centroid at half depth.
  shell.og_m = (0.5 * depth * shell.side_area_m2 + depth * shell.bottom_area_m2) / shell.total_area_m2;
  shell.kg_m = depth - shell.og_m;
  shell.kappa_over_B_sq = shell.inertia_deck_axis_m4 / (shell.total_area_m2 * breadth * breadth) -
                          (shell.og_m / breadth) * (shell.og_m / breadth);
  return shell;
}

SuperstructureProperties superstructure_thin_plate(const std::vector<SuperstructureBox>& boxes,
                                                   double ship_breadth_m) {
  if (boxes.empty()) throw std::invalid_argument("superstructure_thin_plate: the list of boxes is empty");
  if (!(ship_breadth_m > 0)) {
    throw std::invalid_argument("superstructure_thin_plate: ship_breadth_m must be > 0, got " +
                                fmt(ship_breadth_m));
  }
  SuperstructureProperties s;
  double first_moment_m3 = 0;  // sum of area x centroid height above the keel
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const SuperstructureBox& box = boxes[i];
    const std::string where = "superstructure_thin_plate: box " + std::to_string(i) + ": ";
    if (!(box.length_m > 0) || !(box.breadth_m > 0) || !(box.height_m > 0)) {
      throw std::invalid_argument(where + "length_m, breadth_m and height_m must be > 0");
    }
    if (!(box.base_above_keel_m >= 0) || !std::isfinite(box.base_above_keel_m)) {
      throw std::invalid_argument(where + "base_above_keel_m must be >= 0, got " +
                                  fmt(box.base_above_keel_m));
    }
    const double l = box.length_m, b = box.breadth_m, h = box.height_m;
    // Roof at the top of the box, walls centred at half height (Nasu 1991, section 3.3).
    const double kgh = box.base_above_keel_m + h;
    const double kgv = box.base_above_keel_m + 0.5 * h;
    const double roof_area = l * b;
    const double wall_area = 2.0 * h * (l + b);
    s.horizontal_area_m2 += roof_area;
    s.vertical_area_m2 += wall_area;
    first_moment_m3 += roof_area * kgh + wall_area * kgv;
    // I_h: roof about its own centreline plus the shift to the baseline.
    const double roof_inertia = l * b * b * b / 12.0 + roof_area * kgh * kgh;
    // I_v: two transverse walls (b x h, about their centroid), two longitudinal walls at y = +-b/2, shifted.
    const double wall_inertia = 2.0 * (b * h / 12.0) * (b * b + h * h) +
                                2.0 * (l * h * h * h / 12.0 + l * h * (0.5 * b) * (0.5 * b)) +
                                wall_area * kgv * kgv;
    s.inertia_baseline_m4 += roof_inertia + wall_inertia;
  }
  const double area = s.horizontal_area_m2 + s.vertical_area_m2;
  s.kg_m = first_moment_m3 / area;
  s.kappa_over_B_sq = s.inertia_baseline_m4 / (ship_breadth_m * ship_breadth_m * area) -
                      (s.kg_m / ship_breadth_m) * (s.kg_m / ship_breadth_m);
  return s;
}

}  // namespace hydro
