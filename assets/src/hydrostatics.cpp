#include "assets/hydrostatics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace assets {

namespace {

// Running sums of the surface integrals: every one is of the form  sum over wetted triangles of
// (projected signed area n_z dA) x (mean of f over the three edge midpoints), exact for quadratic f.
struct Sums {
  double volume = 0;    // f = w                (w = z - z_wl, >= 0 below the waterplane)
  double moment_x = 0;  // f = x w              -> int x dV
  double moment_y = 0;  // f = y w
  double moment_w = 0;  // f = w^2/2            -> int w dV
  double area = 0;      // f = 1                -> A_w
  double area_x = 0;    // f = x                -> int x dA over the waterplane
  double area_y = 0;    // f = y
  double area_xx = 0;   // f = x^2
  double area_yy = 0;   // f = y^2
  double area_xy = 0;   // f = x y
};

void accumulate(Sums& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                double z_wl) {
  // n_z dA, signed, for the outward winding.
  const double projected = 0.5 * ((b - a).cross(c - a)).z();
  if (projected == 0) return;
  const std::array<Eigen::Vector3d, 3> mid{0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  const double k = projected / 3.0;
  for (const auto& m : mid) {
    const double x = m.x(), y = m.y(), w = m.z() - z_wl;
    s.volume += k * w;
    s.moment_x += k * x * w;
    s.moment_y += k * y * w;
    s.moment_w += k * 0.5 * w * w;
    s.area += k;
    s.area_x += k * x;
    s.area_y += k * y;
    s.area_xx += k * x * x;
    s.area_yy += k * y * y;
    s.area_xy += k * x * y;
  }
}

std::string pct(double relative) {
  std::ostringstream out;
  out << std::showpos << std::fixed << std::setprecision(2) << 100.0 * relative << " %";
  return out.str();
}

}  // namespace

Hydrostatics compute_hydrostatics(const TriangleMesh& mesh, double waterplane_z_m, double section_x_m) {
  if (mesh.triangles.empty() || mesh.vertices_m.empty())
    throw std::invalid_argument("compute_hydrostatics: the mesh has no triangles");
  Hydrostatics h;
  h.waterplane_z_m = waterplane_z_m;
  h.section_x_m = section_x_m;
  h.keel_z_m = -std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices_m) h.keel_z_m = std::max(h.keel_z_m, v.z());
  h.draft_m = h.keel_z_m - waterplane_z_m;

  Sums s;
  Eigen::Vector2d wl_min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d wl_max = -wl_min;
  const auto on_waterline = [&](const Eigen::Vector3d& p) {
    wl_min = wl_min.cwiseMin(p.head<2>());
    wl_max = wl_max.cwiseMax(p.head<2>());
  };
  double section_area = 0;

  for (const auto& t : mesh.triangles) {
    const std::array<Eigen::Vector3d, 3> p{mesh.vertices_m[t[0]], mesh.vertices_m[t[1]],
                                           mesh.vertices_m[t[2]]};
    // A triangle lying in the waterplane is the cap itself, not wetted surface.
    if (std::max({p[0].z(), p[1].z(), p[2].z()}) <= waterplane_z_m) continue;
    // Clip the triangle to the wetted side w >= 0 (Sutherland-Hodgman against one plane; keeps the winding).
    std::array<Eigen::Vector3d, 4> poly;
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& cur = p[i];
      const Eigen::Vector3d& next = p[(i + 1) % 3];
      const double wc = cur.z() - waterplane_z_m, wn = next.z() - waterplane_z_m;
      if (wc >= 0) {
        poly[count++] = cur;
        if (wc == 0) on_waterline(cur);
      }
      if ((wc >= 0) != (wn >= 0)) {
        const double u = wc / (wc - wn);
        Eigen::Vector3d q = cur + u * (next - cur);
        q.z() = waterplane_z_m;
        poly[count++] = q;
        on_waterline(q);
      }
    }
    for (int i = 1; i + 1 < count; ++i) accumulate(s, poly[0], poly[i], poly[i + 1], waterplane_z_m);

    // Section x = section_x: the triangle's cut segment, by Green's theorem in the (y, z) plane with the
    // field (0, w) that vanishes on the waterline: A_x = sum over boundary segments of length * mean(w) *
    // n_z, n the outward in-plane normal (the triangle's normal projected on the section plane).
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    const double in_plane = std::hypot(normal.y(), normal.z());
    if (in_plane == 0) continue;
    std::array<Eigen::Vector3d, 2> seg;
    int seg_count = 0;
    for (int i = 0; i < 3 && seg_count < 2; ++i) {
      const Eigen::Vector3d& cur = p[i];
      const Eigen::Vector3d& next = p[(i + 1) % 3];
      // Half-open sides (x >= section_x counts as ahead), so an edge lying in the plane is counted once.
      const bool ahead_cur = cur.x() >= section_x_m, ahead_next = next.x() >= section_x_m;
      if (ahead_cur == ahead_next) continue;
      const double u = (section_x_m - cur.x()) / (next.x() - cur.x());
      seg[seg_count++] = cur + u * (next - cur);
    }
    if (seg_count != 2) continue;
    // Clip the segment to w >= 0.
    Eigen::Vector3d s0 = seg[0], s1 = seg[1];
    double w0 = s0.z() - waterplane_z_m, w1 = s1.z() - waterplane_z_m;
    if (w0 < 0 && w1 < 0) continue;
    if (w0 < 0 || w1 < 0) {
      const double u = w0 / (w0 - w1);
      const Eigen::Vector3d q = s0 + u * (s1 - s0);
      if (w0 < 0) {
        s0 = q;
        w0 = 0;
      } else {
        s1 = q;
        w1 = 0;
      }
    }
    const double length = std::hypot(s1.y() - s0.y(), s1.z() - s0.z());
    section_area += length * 0.5 * (w0 + w1) * normal.z() / in_plane;
  }

  if (s.volume <= 0)
    throw std::invalid_argument("compute_hydrostatics: nothing is immersed below z = " +
                                std::to_string(waterplane_z_m) + " m (or the mesh is wound inward)");
  h.volume_m3 = s.volume;
  h.centre_of_buoyancy_m = {s.moment_x / s.volume, s.moment_y / s.volume,
                            waterplane_z_m + s.moment_w / s.volume};
  h.lcb_m = h.centre_of_buoyancy_m.x();
  h.kb_m = h.keel_z_m - h.centre_of_buoyancy_m.z();
  h.waterplane_area_m2 = s.area;
  if (s.area > 0) {
    h.centre_of_flotation_m = {s.area_x / s.area, s.area_y / s.area};
    h.inertia_transverse_m4 = s.area_yy - s.area * h.centre_of_flotation_m.y() * h.centre_of_flotation_m.y();
    h.inertia_longitudinal_m4 =
        s.area_xx - s.area * h.centre_of_flotation_m.x() * h.centre_of_flotation_m.x();
  }
  h.bm_transverse_m = h.inertia_transverse_m4 / h.volume_m3;
  h.bm_longitudinal_m = h.inertia_longitudinal_m4 / h.volume_m3;
  h.km_transverse_m = h.kb_m + h.bm_transverse_m;
  h.section_area_m2 = section_area;
  if (wl_max.x() >= wl_min.x()) {
    h.waterline_length_m = wl_max.x() - wl_min.x();
    h.waterline_breadth_m = wl_max.y() - wl_min.y();
  }
  return h;
}

FormCoefficients form_coefficients(const Hydrostatics& h, double length_m, double breadth_m, double draft_m) {
  if (length_m <= 0 || breadth_m <= 0 || draft_m <= 0)
    throw std::invalid_argument("form_coefficients: L, B and d must be > 0");
  FormCoefficients c;
  c.block = h.volume_m3 / (length_m * breadth_m * draft_m);
  c.waterplane = h.waterplane_area_m2 / (length_m * breadth_m);
  c.midship = h.section_area_m2 / (breadth_m * draft_m);
  c.prismatic = c.midship > 0 ? c.block / c.midship : 0;
  return c;
}

std::vector<std::string> compare_hydrostatics(const Hydrostatics& h, const StatedParticulars& stated,
                                              double tolerance) {
  std::vector<std::string> warnings;
  if (stated.ship.length_m <= 0 || stated.ship.beam_m <= 0 || stated.ship.draft_m <= 0) {
    warnings.push_back("compare_hydrostatics: L, B and d must be stated (> 0) to compare");
    return warnings;
  }
  const FormCoefficients c =
      form_coefficients(h, stated.ship.length_m, stated.ship.beam_m, stated.ship.draft_m);
  const auto check = [&](double mesh_value, double stated_value, const char* name) {
    if (stated_value <= 0) return;
    const double relative = (mesh_value - stated_value) / stated_value;
    if (std::abs(relative) > tolerance) {
      std::ostringstream msg;
      msg << name << " from the mesh " << std::setprecision(4) << mesh_value << " differs from the stated "
          << stated_value << " by " << pct(relative) << " (limit " << 100 * tolerance << " %)";
      warnings.push_back(msg.str());
    }
  };
  check(h.draft_m, stated.ship.draft_m, "draft d (m)");
  check(c.block, stated.ship.block_coefficient, "C_b");
  check(c.waterplane, stated.ship.waterplane_coefficient, "C_w");
  check(c.midship, stated.ship.midship_coefficient, "C_m");
  check(h.kb_m, stated.kb_m, "KB (m)");
  if (stated.lcb_stated && std::abs(h.lcb_m - stated.lcb_m) > tolerance * stated.ship.length_m) {
    std::ostringstream msg;
    msg << "LCB from the mesh " << std::setprecision(4) << h.lcb_m << " m differs from the stated "
        << stated.lcb_m << " m by more than " << 100 * tolerance << " % of L";
    warnings.push_back(msg.str());
  }
  return warnings;
}

std::string describe(const Hydrostatics& h, const FormCoefficients& c) {
  // Values that round to zero at 3 decimals print as 0.000, not -0.000.
  const auto z = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "draft d            " << h.draft_m << " m (waterplane z = " << h.waterplane_z_m << " m)\n"
      << "displaced volume   " << std::setprecision(1) << h.volume_m3 << " m^3\n"
      << "waterplane area    " << h.waterplane_area_m2 << " m^2\n"
      << std::setprecision(3) << "waterline L x B    " << h.waterline_length_m << " x "
      << h.waterline_breadth_m << " m\n"
      << "midship section    " << h.section_area_m2 << " m^2 (x = " << h.section_x_m << " m)\n"
      << "C_b C_w C_m C_p    " << std::setprecision(4) << c.block << " " << c.waterplane << " " << c.midship
      << " " << c.prismatic << "\n"
      << std::setprecision(3) << "LCB                " << z(h.lcb_m) << " m forward of the origin\n"
      << "KB                 " << h.kb_m << " m\n"
      << "BM (transverse)    " << h.bm_transverse_m << " m  (I_T " << std::setprecision(0)
      << h.inertia_transverse_m4 << " m^4)\n"
      << std::setprecision(3) << "KM                 " << h.km_transverse_m << " m\n"
      << "BM_L               " << h.bm_longitudinal_m << " m\n";
  return out.str();
}

}  // namespace assets
