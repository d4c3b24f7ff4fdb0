#include "engine/clearance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace engine {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The point of segment [a, b] nearest p: its parameter t in [0, 1].
double segment_parameter(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

// Andrew's monotone chain: the convex hull of points (indices into pts, counter-clockwise in (x, y)), into
// out (scratch, cleared). order: scratch for the sorted indices.
void convex_hull(const std::vector<Eigen::Vector2d>& pts, std::vector<std::size_t>& order,
                 std::vector<std::size_t>& out) {
  order.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pts[a].x() < pts[b].x() || (pts[a].x() == pts[b].x() && pts[a].y() < pts[b].y());
  });
  out.clear();
  if (pts.size() < 3) {
    out = order;
    return;
  }
  out.resize(2 * pts.size());
  std::size_t k = 0;
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    return cross2(pts[a] - pts[o], pts[b] - pts[o]);
  };
  for (std::size_t i : order) {
    while (k >= 2 && turn(out[k - 2], out[k - 1], i) <= 0) --k;
    out[k++] = i;
  }
  for (std::size_t n = order.size() - 1, lower = k + 1; n-- > 0;) {
    const std::size_t i = order[n];
    while (k >= lower && turn(out[k - 2], out[k - 1], i) <= 0) --k;
    out[k++] = i;
  }
  out.resize(k - 1);
}

// A point c inside the convex hull of q (a bank corner inside the silhouette: a contact, rare): minus its
// distance to the hull's boundary, at the boundary point (1 - t) q[i] + t q[j].
double depth_in_hull(const Eigen::Vector2d& c, const std::vector<Eigen::Vector2d>& q, std::size_t& i,
                     std::size_t& j, double& t) {
  static thread_local std::vector<std::size_t> order, hull;
  convex_hull(q, order, hull);
  double d = kInf;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const std::size_t a = hull[k], b = hull[(k + 1) % hull.size()];
    const double u = segment_parameter(c, q[a], q[b]);
    const double e = (q[a] + u * (q[b] - q[a]) - c).norm();
    if (e < d) d = e, i = a, j = b, t = u;
  }
  return -d;
}

// The first index i in [0, n) of the smallest value(i) below +infinity, NaNs skipped, and n if there is none:
// what a loop keeping each strictly smaller value finds. On SSE2, value.packet(i) gives the values of i and
// i + 1 (the same bits as value(i), value(i + 1)); eight lanes each keep the first of their own smallest,
// then the smallest wins (the lower index of equals) and value(i) the last few. (Eigen 3.4's minCoeff(&index)
// is a scalar loop.)
template <class Value>
std::size_t first_minimum(std::size_t n, const Value& value) {
  std::size_t i = 0, best_i = n;
  double best = kInf;
#if defined(__SSE2__)
  // Four packets a step: eight lanes, each its own chain (lane l sees the indices = l mod 8, in order).
  constexpr int kPackets = 4;
  if (n >= 2 * kPackets) {
    __m128d lane_best[kPackets], lane_index[kPackets], index[kPackets];
    for (int p = 0; p < kPackets; ++p) {
      lane_best[p] = _mm_set1_pd(kInf), lane_index[p] = _mm_set1_pd(-1.0);
      index[p] = _mm_set_pd(2.0 * p + 1, 2.0 * p);
    }
    const __m128d step = _mm_set1_pd(2.0 * kPackets);
    for (; i + 2 * kPackets <= n; i += 2 * kPackets) {
      for (int p = 0; p < kPackets; ++p) {
        const __m128d x = value.packet(i + 2 * static_cast<std::size_t>(p));
        const __m128d smaller = _mm_cmplt_pd(x, lane_best[p]);
        lane_best[p] = _mm_min_pd(x, lane_best[p]);  // x < best ? x : best
        lane_index[p] = _mm_or_pd(_mm_and_pd(smaller, index[p]), _mm_andnot_pd(smaller, lane_index[p]));
        index[p] = _mm_add_pd(index[p], step);
      }
    }
    for (int p = 0; p < kPackets; ++p) {
      double lane_value[2], lane_at[2];
      _mm_storeu_pd(lane_value, lane_best[p]);
      _mm_storeu_pd(lane_at, lane_index[p]);
      for (int lane = 0; lane < 2; ++lane) {
        if (lane_at[lane] < 0) continue;
        const auto k = static_cast<std::size_t>(lane_at[lane]);
        if (lane_value[lane] < best || (lane_value[lane] == best && k < best_i))
          best = lane_value[lane], best_i = k;
      }
    }
  }
#endif
  for (; i < n; ++i) {  // (after every lane's index: only a smaller value wins)
    const double x = value(i);
    if (x < best) best = x, best_i = i;
  }
  return best_i;
}

// The values of first_minimum(). Each operator()(i) is the formula of measure_reference(); packet(i) the same
// operations on two points.
struct GapOverBed {  // depth - z (the bed)
  double depth;
  const double* z;
  double operator()(std::size_t i) const { return depth - z[i]; }
#if defined(__SSE2__)
  __m128d packet(std::size_t i) const { return _mm_sub_pd(_mm_set1_pd(depth), _mm_loadu_pd(z + i)); }
#endif
};
struct Stored {  // v[i]
  const double* v;
  double operator()(std::size_t i) const { return v[i]; }
#if defined(__SSE2__)
  __m128d packet(std::size_t i) const { return _mm_loadu_pd(v + i); }
#endif
};
struct SquaredDistance {  // |(w, z) - c|^2, w = sign offset
  double sign, c_w, c_z;
  const double* offset;
  const double* z;
  double operator()(std::size_t i) const {
    const double dw = sign * offset[i] - c_w, dz = z[i] - c_z;
    return dw * dw + dz * dz;
  }
#if defined(__SSE2__)
  __m128d packet(std::size_t i) const {
    const __m128d dw = _mm_sub_pd(_mm_mul_pd(_mm_set1_pd(sign), _mm_loadu_pd(offset + i)), _mm_set1_pd(c_w));
    const __m128d dz = _mm_sub_pd(_mm_loadu_pd(z + i), _mm_set1_pd(c_z));
    return _mm_add_pd(_mm_mul_pd(dw, dw), _mm_mul_pd(dz, dz));
  }
#endif
};
struct NegatedSupport {  // -((w, z) . d): its smallest is the largest dot, exactly
  double sign, d_w, d_z;
  const double* offset;
  const double* z;
  double operator()(std::size_t i) const { return -((sign * offset[i]) * d_w + z[i] * d_z); }
#if defined(__SSE2__)
  __m128d packet(std::size_t i) const {
    const __m128d w = _mm_mul_pd(_mm_set1_pd(sign), _mm_loadu_pd(offset + i));
    const __m128d dot =
        _mm_add_pd(_mm_mul_pd(w, _mm_set1_pd(d_w)), _mm_mul_pd(_mm_loadu_pd(z + i), _mm_set1_pd(d_z)));
    return _mm_xor_pd(dot, _mm_set1_pd(-0.0));
  }
#endif
};
// A point's lower bound of its distance to a bank's solid: the largest of n . (w, z) - c over the planes, in
// their order from -infinity (std::max(bound, value)), -infinity where it is <= 0 (inside the solid's hull);
// stored in lower[i] as it is given. At most kMaxPlanes planes.
struct BankLowerBound {
  static constexpr std::size_t kMaxPlanes = 8;
  double sign;
  std::array<Eigen::Vector3d, kMaxPlanes> planes;  // (n_w, n_z, c)
  std::size_t plane_count = 0;
  const double* offset;
  const double* z;
  double* lower;
#if defined(__SSE2__)
  __m128d n_w[kMaxPlanes], n_z[kMaxPlanes], c[kMaxPlanes];
#endif
  BankLowerBound(double sign_, const Eigen::Vector3d* planes_, std::size_t count, const double* offset_,
                 const double* z_, double* lower_)
      : sign(sign_), plane_count(std::min(count, kMaxPlanes)), offset(offset_), z(z_), lower(lower_) {
    for (std::size_t k = 0; k < plane_count; ++k) {
      planes[k] = planes_[k];
#if defined(__SSE2__)
      n_w[k] = _mm_set1_pd(planes_[k].x()), n_z[k] = _mm_set1_pd(planes_[k].y()),
      c[k] = _mm_set1_pd(planes_[k].z());
#endif
    }
  }
  double operator()(std::size_t i) const {
    const double w = sign * offset[i];
    double bound = -kInf;
    for (std::size_t k = 0; k < plane_count; ++k) {
      const Eigen::Vector3d& h = planes[k];
      bound = std::max(bound, h.x() * w + h.y() * z[i] - h.z());
    }
    return lower[i] = bound <= 0.0 ? -kInf : bound;
  }
#if defined(__SSE2__)
  __m128d packet(std::size_t i) const {
    const __m128d w = _mm_mul_pd(_mm_set1_pd(sign), _mm_loadu_pd(offset + i));
    const __m128d zi = _mm_loadu_pd(z + i);
    __m128d bound = _mm_set1_pd(-kInf);
    for (std::size_t k = 0; k < plane_count; ++k) {
      const __m128d v = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(n_w[k], w), _mm_mul_pd(n_z[k], zi)), c[k]);
      bound = _mm_max_pd(v, bound);  // std::max(bound, v): v > bound ? v : bound
    }
    const __m128d inside = _mm_cmple_pd(bound, _mm_setzero_pd());
    bound = _mm_or_pd(_mm_and_pd(inside, _mm_set1_pd(-kInf)), _mm_andnot_pd(inside, bound));
    _mm_storeu_pd(lower + i, bound);
    return bound;
  }
#endif
};

// The smallest and largest of v[0, n) with NaNs skipped (a loop of std::min and std::max from +-infinity), on
// packed doubles.
void extremes(const double* v, std::size_t n, double& smallest, double& largest) {
  std::size_t i = 0;
  smallest = kInf, largest = -kInf;
#if defined(__SSE2__)
  __m128d lo[2] = {_mm_set1_pd(kInf), _mm_set1_pd(kInf)}, hi[2] = {_mm_set1_pd(-kInf), _mm_set1_pd(-kInf)};
  for (; i + 4 <= n; i += 4) {
    for (int p = 0; p < 2; ++p) {
      const __m128d x = _mm_loadu_pd(v + i + 2 * static_cast<std::size_t>(p));
      lo[p] = _mm_min_pd(x, lo[p]);  // x < lo ? x : lo
      hi[p] = _mm_max_pd(x, hi[p]);  // x > hi ? x : hi
    }
  }
  double l[4], h[4];
  _mm_storeu_pd(l, lo[0]), _mm_storeu_pd(l + 2, lo[1]);
  _mm_storeu_pd(h, hi[0]), _mm_storeu_pd(h + 2, hi[1]);
  for (int k = 0; k < 4; ++k) smallest = std::min(smallest, l[k]), largest = std::max(largest, h[k]);
#endif
  for (; i < n; ++i) smallest = std::min(smallest, v[i]), largest = std::max(largest, v[i]);
}

// A cloud of 2-D points as points (measure_reference()'s): the nearest point to c and the support point in
// direction d by plain loops.
struct PointCloud {
  const std::vector<Eigen::Vector2d>& q;
  Eigen::Vector2d operator[](std::size_t k) const { return q[k]; }
  std::size_t nearest(const Eigen::Vector2d& c) const {
    std::size_t a = 0;
    double best = kInf;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const double d2 = (q[k] - c).squaredNorm();
      if (d2 < best) best = d2, a = k;
    }
    return a;
  }
  std::size_t support(const Eigen::Vector2d& d, double& h) const {
    std::size_t s = 0;
    h = -kInf;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const double v = q[k].dot(d);
      if (v > h) h = v, s = k;
    }
    return s;
  }
};

// The same cloud as the points' offsets and z (measure()'s; w = sign offset): the same values and the same
// first index of the extreme, on packed doubles.
struct PackedCloud {
  double sign;
  const double* offset;
  const double* z;
  std::size_t n;
  // Optional (uniform sections): each point's lower bound of its distance to the bank's solid hull, which
  // holds every corner, so also of its distance to a corner; and a point likely near the corner.
  const double* lower = nullptr;
  std::size_t guess = 0;
  Eigen::Vector2d operator[](std::size_t k) const { return Eigen::Vector2d(sign * offset[k], z[k]); }
  std::size_t nearest(const Eigen::Vector2d& c) const {
    const SquaredDistance value{sign, c.x(), c.y(), offset, z};
    double best = lower ? value(guess) : kInf;
    if (!(best < kInf)) {
      const std::size_t a = first_minimum(n, value);
      return a < n ? a : 0;
    }
    // From the guess, each point in order whose bound does not rule it out (a bound beyond the best distance
    // by more than the round-off: that point is farther), the first of equals.
    std::size_t a = guess;
    double reach = std::sqrt(best) * (1 + 1e-9) + 1e-9;
    for (std::size_t k = 0; k < n; ++k) {
      if (lower[k] > reach) continue;
      const double d2 = value(k);
      if (d2 < best || (d2 == best && k < a)) {
        best = d2, a = k;
        reach = std::sqrt(best) * (1 + 1e-9) + 1e-9;
      }
    }
    return a;
  }
  std::size_t support(const Eigen::Vector2d& d, double& h) const {
    const NegatedSupport value{sign, d.x(), d.y(), offset, z};
    const std::size_t s = first_minimum(n, value);
    h = s < n ? -value(s) : -kInf;
    return s < n ? s : 0;
  }
};

// The nearest point of the convex hull of a cloud to c (2-D GJK on the cloud's support function): a point
// (1 - t) q[i] + t q[j]; inside = c lies in the hull (then distance 0 and no point). Cloud: PointCloud or
// PackedCloud (the same bits).
struct CloudNearest {
  double distance_m = kInf;
  bool inside = false;
  std::size_t i = 0, j = 0;
  double t = 0;
};
template <class Cloud>
CloudNearest nearest_on_cloud_hull(const Eigen::Vector2d& c, const Cloud& q) {
  CloudNearest out;
  std::size_t a = q.nearest(c);
  std::size_t b = a;  // the simplex: the point a (b == a) or the segment a b
  double t = 0;
  Eigen::Vector2d x = q[a];
  for (int iteration = 0; iteration < 64; ++iteration) {
    const Eigen::Vector2d d = c - x;
    const double dd = d.squaredNorm();
    if (dd <= 1e-24) {
      out.inside = true;
      break;
    }
    double h = -kInf;
    const std::size_t s = q.support(d, h);
    if (h - x.dot(d) <= 1e-12 * dd + 1e-15 || s == a || s == b) break;  // x is the nearest point
    if (a == b) {
      const double u = segment_parameter(c, q[a], q[s]);
      if (u >= 1.0) {
        a = b = s, t = 0;
      } else {
        b = s, t = u;
      }
    } else {
      // The triangle a, b, s: c inside it lies inside the hull; else the nearer of the edges through s.
      const double d1 = cross2(q[b] - q[a], c - q[a]), d2 = cross2(q[s] - q[b], c - q[b]),
                   d3 = cross2(q[a] - q[s], c - q[s]);
      if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) {
        out.inside = true;
        break;
      }
      const double ua = segment_parameter(c, q[a], q[s]), ub = segment_parameter(c, q[b], q[s]);
      const Eigen::Vector2d pa = q[a] + ua * (q[s] - q[a]), pb = q[b] + ub * (q[s] - q[b]);
      if ((pa - c).squaredNorm() <= (pb - c).squaredNorm()) {
        b = s, t = ua;
      } else {
        a = b, b = s, t = ub;
      }
      if (t >= 1.0) a = b, t = 0;
      if (t <= 0.0) b = a, t = 0;
    }
    const Eigen::Vector2d next = q[a] + t * (q[b] - q[a]);
    if ((c - next).squaredNorm() >= dd) break;  // no progress (round-off)
    x = next;
  }
  out.i = a, out.j = b, out.t = t;
  out.distance_m = out.inside ? 0.0 : (c - x).norm();
  return out;
}

}  // namespace

ClearanceProbe::ClearanceProbe(const CanalGeometry& canal, std::vector<Eigen::Vector3d> points_B_m,
                               double margin_m, double keel_z_B_m)
    : canal_(&canal), points_B_m_(std::move(points_B_m)), margin_m_(margin_m), keel_z_B_m_(keel_z_B_m) {
  if (points_B_m_.empty()) throw std::invalid_argument("ClearanceProbe: no hull points");
  for (const Eigen::Vector3d& b : points_B_m_) reach_m_ = std::max(reach_m_, b.head<2>().norm());
  Eigen::Vector3d lo = points_B_m_.front(), hi = points_B_m_.front();
  for (const Eigen::Vector3d& b : points_B_m_) lo = lo.cwiseMin(b), hi = hi.cwiseMax(b);
  box_centre_B_m_ = 0.5 * (lo + hi);
  box_half_B_m_ = 0.5 * (hi - lo);
  uniform_ = canal.uniform_section();
  const double station = canal.shorthand() ? 0.0 : canal.config().stations.front().station_m;
  banks_[0] = bank_at(BankSide::port, station);
  banks_[1] = bank_at(BankSide::starboard, station);
  const std::size_t n = points_B_m_.size();
  x_B_m_.resize(n), y_B_m_.resize(n), z_B_m_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    x_B_m_[i] = points_B_m_[i].x(), y_B_m_[i] = points_B_m_[i].y(), z_B_m_[i] = points_B_m_[i].z();
  station_m_.resize(n), offset_m_.resize(n), z_m_.resize(n), lower_bound_.resize(n);
  section_.resize(n);
}

ClearanceProbe::Bank ClearanceProbe::bank_at(BankSide side, double station_m) const {
  const CanalGeometry& canal = *canal_;
  const hydro::CrossSection section = canal.section_at(station_m);
  const std::vector<Eigen::Vector2d>& profile =
      side == BankSide::port ? section.port.points_m : section.starboard.points_m;
  Bank bank;
  const Eigen::Vector2d top = profile.back();
  bank.surface.push_back(top + Eigen::Vector2d(canal.config().bank_top_width_m, 0.0));
  for (std::size_t i = profile.size(); i-- > 0;) bank.surface.push_back(profile[i]);
  bank.surface.back().y() = section.depth_m;
  bank.toe_w_m = bank.surface.back().x();
  bank.top_z_m = top.y();
  bank.bottom_z_m = section.depth_m + canal.config().solid_thickness_m;
  // The convex hull of the solid: the surface closed below the bed.
  std::vector<Eigen::Vector2d> solid = bank.surface;
  solid.emplace_back(bank.toe_w_m, bank.bottom_z_m);
  solid.emplace_back(bank.surface.front().x(), bank.bottom_z_m);
  std::vector<std::size_t> order, hull;
  convex_hull(solid, order, hull);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : solid) centroid += p;
  centroid /= static_cast<double>(solid.size());
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d a = solid[hull[k]], b = solid[hull[(k + 1) % hull.size()]];
    Eigen::Vector2d n(b.y() - a.y(), a.x() - b.x());
    if (n.norm() <= 0.0) continue;
    n.normalize();
    if (n.dot(centroid - a) > 0) n = -n;  // outward
    bank.hull_planes.emplace_back(n.x(), n.y(), n.dot(a));
  }
  // Convex corners of the solid facing the water: interior points of the surface where the solid's angle is
  // below 180 degrees (the bisector between the two edges lies in the solid).
  for (std::size_t k = 1; k + 1 < bank.surface.size(); ++k) {
    const Eigen::Vector2d v = bank.surface[k];
    const Eigen::Vector2d u = (bank.surface[k - 1] - v).normalized() + (bank.surface[k + 1] - v).normalized();
    if (u.norm() < 1e-9) continue;
    const Eigen::Vector2d m = v + 1e-3 * u.normalized();
    if (m.y() > bank.top_z_m && m.x() > canal.half_width_at_depth_m(side, station_m, m.y()))
      bank.corners.push_back(v);
  }
  return bank;
}

double ClearanceProbe::bank_distance(const Bank& bank, BankSide side, double station_m,
                                     const Eigen::Vector2d& p, Eigen::Vector2d& nearest) const {
  double best = kInf;
  for (std::size_t k = 0; k + 1 < bank.surface.size(); ++k) {
    const Eigen::Vector2d& a = bank.surface[k];
    const Eigen::Vector2d& b = bank.surface[k + 1];
    const Eigen::Vector2d q = a + segment_parameter(p, a, b) * (b - a);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best) best = d2, nearest = q;
  }
  const double d = std::sqrt(best);
  const bool inside = p.x() > bank.toe_w_m && p.y() >= bank.top_z_m && p.y() <= bank.bottom_z_m &&
                      p.x() > canal_->half_width_at_depth_m(side, station_m, p.y());
  return inside ? -d : d;
}

double ClearanceProbe::margin_along(bool keel, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                    double d) const {
  if (!keel) return margin_m_;
  const Eigen::Vector2d u = to - from;
  const double length = u.norm();
  const double u_z = length > 0 ? (d < 0 ? -1.0 : 1.0) * u.y() / length : 0.0;
  return margin_m_ * (1.0 - std::max(0.0, u_z));
}

bool ClearanceProbe::affine_at(const CanalLocation& g_location) const {
  const CanalGeometry& canal = *canal_;
  const std::size_t seg = g_location.segment;
  const SegmentList& segments = canal.config().segments;
  const bool straight = segments.empty() || segments[seg].kind == CanalSegment::Kind::straight;
  const bool last = seg + 1 >= canal.segment_count();
  const double seg_start = canal.segment_start_station_m(seg);
  const double seg_end = last ? canal.length_m() : canal.segment_start_station_m(seg + 1);
  const double s_g = g_location.station_m;
  return straight && (seg == 0 || s_g - reach_m_ >= seg_start) && (last || s_g + reach_m_ <= seg_end);
}

std::array<double, 3> ClearanceProbe::lower_bounds(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R,
                                                   const CanalLocation& g_location) const {
  std::array<double, 3> out{-kInf, -kInf, -kInf};
  if (!uniform_ || !affine_at(g_location)) return out;
  const double ca = std::cos(g_location.axis_heading_rad), sa = std::sin(g_location.axis_heading_rad);
  // The smallest value over the hull of a linear function a . (R b): the box's.
  const auto box_min = [&](const Eigen::Vector3d& a_earth) {
    const Eigen::Vector3d m = R.transpose() * a_earth;
    return m.dot(box_centre_B_m_) - m.cwiseAbs().dot(box_half_B_m_);
  };
  // The bed: depth - z >= depth - (g_z + max over the hull of z).
  out[2] = canal_->depth_m(g_location.station_m) - g_m.z() + box_min(Eigen::Vector3d(0, 0, -1));
  for (int side_index = 0; side_index < 2; ++side_index) {
    const double sign = side_index == 0 ? -1.0 : 1.0;
    const Bank& bank = banks_[static_cast<std::size_t>(side_index)];
    // Each half-plane n . (w, z) <= c of the solid's hull: min over the hull of (n . p - c) bounds the
    // distance from below (the largest over the planes, by the minimax inequality); w = sign (o_G + ...).
    double bound = -kInf;
    for (const Eigen::Vector3d& h : bank.hull_planes) {
      const Eigen::Vector3d a(h.x() * sign * -sa, h.x() * sign * ca, h.y());
      const double at_g = h.x() * sign * g_location.offset_m + h.y() * g_m.z();
      bound = std::max(bound, at_g + box_min(a) - h.z());
    }
    out[static_cast<std::size_t>(side_index)] = bound - margin_m_;
  }
  return out;
}

// A straight segment's frame about G: station, offset and z (m) of a body point b are G + R b in the axis'
// frame, with G at (s_g, o_g, z_g) and the axis heading's cosine ca and sine sa. R b is summed in the order
// of Eigen's 3 x 3 product (rows x and y (a0 + a1) + a2, row z a0 + (a1 + a2)), so that the bits are those of
// measure_reference().
struct ClearanceProbe::AxisFrame {
  double r00, r01, r02, r10, r11, r12, r20, r21, r22;
  double s_g, o_g, z_g, ca, sa;
  AxisFrame(const Eigen::Matrix3d& R, double s, double o, double z, double c, double si)
      : r00(R(0, 0)),
        r01(R(0, 1)),
        r02(R(0, 2)),
        r10(R(1, 0)),
        r11(R(1, 1)),
        r12(R(1, 2)),
        r20(R(2, 0)),
        r21(R(2, 1)),
        r22(R(2, 2)),
        s_g(s),
        o_g(o),
        z_g(z),
        ca(c),
        sa(si) {}
  double station_m(double bx, double by, double bz) const {
    const double rx = (r00 * bx + r01 * by) + r02 * bz;
    const double ry = (r10 * bx + r11 * by) + r12 * bz;
    return s_g + ca * rx + sa * ry;
  }
  // Offset and z (and, if kStation, the station) of n body points (x, y, z), on packed doubles.
  template <bool kStation>
  void coordinates(std::size_t n, const double* __restrict bx, const double* __restrict by,
                   const double* __restrict bz, double* __restrict station, double* __restrict offset,
                   double* __restrict z) const {
    for (std::size_t i = 0; i < n; ++i) {
      const double rx = (r00 * bx[i] + r01 * by[i]) + r02 * bz[i];
      const double ry = (r10 * bx[i] + r11 * by[i]) + r12 * bz[i];
      const double rz = r20 * bx[i] + (r21 * by[i] + r22 * bz[i]);
      if constexpr (kStation) station[i] = s_g + ca * rx + sa * ry;
      offset[i] = o_g - sa * rx + ca * ry;
      z[i] = z_g + rz;
    }
  }
};

double ClearanceProbe::station_of(const AxisFrame* frame, std::size_t i) const {
  return frame ? frame->station_m(x_B_m_[i], y_B_m_[i], z_B_m_[i]) : station_m_[i];
}

ShipClearance ClearanceProbe::measure(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R,
                                      const CanalLocation& g_location, std::size_t& hint,
                                      const Surfaces& which) const {
  const CanalGeometry& canal = *canal_;
  const std::size_t n = points_B_m_.size();
  double* const station = station_m_.data();
  double* const offset = offset_m_.data();
  double* const z = z_m_.data();
  ShipClearance out;

  // 1. Every hull point's station, offset and depth. Within one straight segment that is a rotation about G
  // in the axis' frame; elsewhere (a bend, a joint within the ship's reach) each point is located.
  // In a uniform section within one straight segment only the reported points' stations are computed
  // (station_of()).
  const double s_g = g_location.station_m;
  std::optional<AxisFrame> frame;
  if (affine_at(g_location)) {
    frame.emplace(R, s_g, g_location.offset_m, g_m.z(), std::cos(g_location.axis_heading_rad),
                  std::sin(g_location.axis_heading_rad));
    if (!uniform_) {
      frame->coordinates<true>(n, x_B_m_.data(), y_B_m_.data(), z_B_m_.data(), station, offset, z);
      frame.reset();
    } else {
      frame->coordinates<false>(n, x_B_m_.data(), y_B_m_.data(), z_B_m_.data(), nullptr, offset, z);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d p = g_m + R * points_B_m_[i];
      const CanalLocation loc = canal.locate(p.head<2>(), hint);
      station[i] = loc.station_m, offset[i] = loc.offset_m, z[i] = p.z();
    }
  }

  const AxisFrame* const f = frame ? &*frame : nullptr;  // null: station_m_ holds every station

  // 2. The bed: the lowest point over the local depth (the first of equals).
  if (which[2]) {
    const double uniform_depth = uniform_ ? canal.depth_m(s_g) : 0.0;
    std::size_t i = n;
    if (uniform_) {
      i = first_minimum(n, GapOverBed{uniform_depth, z});
    } else {
      double* const gap = lower_bound_.data();
      for (std::size_t k = 0; k < n; ++k) gap[k] = canal.depth_m(station[k]) - z[k];
      i = first_minimum(n, Stored{gap});
    }
    if (i < n) {
      SurfaceClearance& bed = out.bed;
      const double depth = uniform_ ? uniform_depth : canal.depth_m(station[i]);
      bed.distance_m = depth - z[i];
      bed.hull_point_B_m = points_B_m_[i];
      bed.surface_station_m = station_of(f, i);
      bed.surface_offset_m = offset[i];
      bed.surface_z_m = depth;
    }
  }

  // 3. Each bank, with the points' box of offset and z (one for both sides).
  if (!which[0] && !which[1]) return out;
  PointsBox box;
  extremes(offset, n, box.offset_min_m, box.offset_max_m);
  extremes(z, n, box.z_min_m, box.z_max_m);
  for (int side_index = 0; side_index < 2; ++side_index) {
    if (!which[static_cast<std::size_t>(side_index)]) continue;
    const BankSide side = side_index == 0 ? BankSide::port : BankSide::starboard;
    SurfaceClearance& result = out.surface(static_cast<std::size_t>(side_index));
    if (uniform_) {
      measure_bank(side_index, banks_[static_cast<std::size_t>(side_index)], s_g, f, box, result);
    } else {
      measure_bank(side_index, bank_at(side, s_g), s_g, f, box, result);
    }
  }
  return out;
}

void ClearanceProbe::measure_bank(int side_index, const Bank& bank, double s_g, const AxisFrame* frame,
                                  const PointsBox& box, SurfaceClearance& result) const {
  const CanalGeometry& canal = *canal_;
  const std::size_t n = points_B_m_.size();
  const BankSide side = side_index == 0 ? BankSide::port : BankSide::starboard;
  const double sign = side == BankSide::port ? -1.0 : 1.0;
  const double* const station = station_m_.data();
  const double* const offset = offset_m_.data();
  const double* const z = z_m_.data();
  double* const lower = lower_bound_.data();
  // The points' section coordinates (w, z), w = sign offset the outward distance from the axis, and their
  // box.
  PackedCloud silhouette{sign, offset, z, n};
  const double w_min = sign > 0 ? box.offset_min_m : -box.offset_max_m;
  const double w_max = sign > 0 ? box.offset_max_m : -box.offset_min_m;
  const double z_min = box.z_min_m, z_max = box.z_max_m;

  // Each point's lower bound (BankLowerBound), and the point of the smallest, measured first. A plane whose
  // largest value on the points' box lies below another's smallest (by more than the values' round-off) is
  // never the largest: it is left out, and every bound keeps its bits.
  std::size_t first = 0;
  if (uniform_) {
    const std::vector<Eigen::Vector3d>& planes = bank.hull_planes;
    if (planes.size() <= BankLowerBound::kMaxPlanes) {
      std::array<Eigen::Vector3d, BankLowerBound::kMaxPlanes> kept;
      std::size_t kept_count = 0;
      std::array<double, BankLowerBound::kMaxPlanes> lo{}, hi{};
      double largest_lo = -kInf;
      for (std::size_t k = 0; k < planes.size(); ++k) {
        const Eigen::Vector3d& h = planes[k];
        const double w_lo = h.x() >= 0 ? w_min : w_max, w_hi = h.x() >= 0 ? w_max : w_min;
        const double z_lo = h.y() >= 0 ? z_min : z_max, z_hi = h.y() >= 0 ? z_max : z_min;
        const double round_off =
            1e-9 * (std::abs(h.x()) * (std::abs(w_lo) + std::abs(w_hi)) +
                    std::abs(h.y()) * (std::abs(z_lo) + std::abs(z_hi)) + std::abs(h.z()) + 1.0);
        lo[k] = h.x() * w_lo + h.y() * z_lo - h.z() - round_off;
        hi[k] = h.x() * w_hi + h.y() * z_hi - h.z() + round_off;
        largest_lo = std::max(largest_lo, lo[k]);
      }
      for (std::size_t k = 0; k < planes.size(); ++k)
        if (!(hi[k] < largest_lo)) kept[kept_count++] = planes[k];
      first = first_minimum(n, BankLowerBound(sign, kept.data(), kept_count, offset, z, lower));
    } else {  // more planes than the packed bound holds: the plain loop
      for (std::size_t i = 0; i < n; ++i) {
        double v = -kInf;
        for (const Eigen::Vector3d& h : planes)
          v = std::max(v, h.x() * (sign * offset[i]) + h.y() * z[i] - h.z());
        lower[i] = v <= 0.0 ? -kInf : v;
      }
      first = first_minimum(n, Stored{lower});
    }
    if (first == n) first = 0;
  } else {
    for (std::size_t i = 0; i < n; ++i) lower[i] = -kInf;
  }
  double best = kInf;
  std::size_t best_i = first;
  Eigen::Vector2d best_surface = Eigen::Vector2d::Zero();
  const auto measure_point = [&](std::size_t i) {
    const Eigen::Vector2d p = silhouette[i];
    Eigen::Vector2d nearest;
    double d = bank_distance(bank, side, s_g, p, nearest);
    if (!uniform_) d = canal.bank_distance_m(side, station[i], offset[i], z[i]);
    d -= margin_along(points_B_m_[i].z() == keel_z_B_m_, p, nearest, d);
    if (d < best) best = d, best_i = i, best_surface = nearest;
  };
  measure_point(first);
  // Then each other point whose bound less the margin lies below the best so far, in order (on SSE2 two at a
  // time: a pair that fails the test is skipped, the second of a pair is tested again after the first).
  const double margin = margin_m_;
  std::size_t next = 0;
#if defined(__SSE2__)
  for (; next + 2 <= n; next += 2) {
    const __m128d below =
        _mm_cmplt_pd(_mm_sub_pd(_mm_loadu_pd(lower + next), _mm_set1_pd(margin)), _mm_set1_pd(best));
    const int mask = _mm_movemask_pd(below);
    if (mask == 0) continue;
    if ((mask & 1) && next != first) measure_point(next);
    if ((mask & 2) && lower[next + 1] - margin < best && next + 1 != first) measure_point(next + 1);
  }
#endif
  for (; next < n; ++next) {
    if (lower[next] - margin < best && next != first) measure_point(next);
  }
  result.distance_m = best;
  result.hull_point_B_m = points_B_m_[best_i];
  result.surface_station_m = station_of(frame, best_i);
  result.surface_offset_m = sign * best_surface.x();
  result.surface_z_m = best_surface.y();

  // The bank's convex corners against the hull's silhouette in the section plane (a uniform section's
  // bounds prune the search for the nearest point, from the bank's).
  if (uniform_) silhouette.lower = lower, silhouette.guess = best_i;
  for (const Eigen::Vector2d& c : bank.corners) {
    const double dw = std::max({w_min - c.x(), c.x() - w_max, 0.0});
    const double dz = std::max({z_min - c.y(), c.y() - z_max, 0.0});
    if (std::hypot(dw, dz) - margin_m_ >= result.distance_m) continue;  // the silhouette's box is farther
    // The silhouette's nearest point (GJK on its support function); a corner inside it (a contact: rare)
    // gets its depth to the silhouette's boundary, from the silhouette's convex hull.
    const CloudNearest near = nearest_on_cloud_hull(c, silhouette);
    double d = near.distance_m;
    std::size_t i = near.i, j = near.j;
    double t = near.t;
    if (near.inside) {
      for (std::size_t k = 0; k < n; ++k) section_[k] = silhouette[k];
      d = depth_in_hull(c, section_, i, j, t);
    }
    {
      const Eigen::Vector2d hull_point = (1 - t) * silhouette[i] + t * silhouette[j];
      const bool keel = points_B_m_[i].z() == keel_z_B_m_ && points_B_m_[j].z() == keel_z_B_m_;
      d -= margin_along(keel, hull_point, c, d);
    }
    if (d < result.distance_m) {
      result.distance_m = d;
      result.hull_point_B_m = (1 - t) * points_B_m_[i] + t * points_B_m_[j];
      result.surface_station_m = (1 - t) * station_of(frame, i) + t * station_of(frame, j);
      result.surface_offset_m = sign * c.x();
      result.surface_z_m = c.y();
    }
  }
}

ShipClearance ClearanceProbe::measure_reference(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R,
                                                const CanalLocation& g_location, std::size_t& hint,
                                                const Surfaces& which) const {
  const CanalGeometry& canal = *canal_;
  const std::size_t n = points_B_m_.size();
  ShipClearance out;
  std::vector<Eigen::Vector3d> at(n);
  std::vector<Eigen::Vector2d> section(n);
  std::vector<double> lower_bound(n), section_w(n), section_z(n);

  // 1. Every hull point's station, offset and depth. Within one straight segment that is a rotation about G
  // in the axis' frame; elsewhere (a bend, a joint within the ship's reach) each point is located.
  const double s_g = g_location.station_m;
  if (affine_at(g_location)) {
    const double ca = std::cos(g_location.axis_heading_rad), sa = std::sin(g_location.axis_heading_rad);
    const double o_g = g_location.offset_m, z_g = g_m.z();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d r = R * points_B_m_[i];
      at[i] = Eigen::Vector3d(s_g + ca * r.x() + sa * r.y(), o_g - sa * r.x() + ca * r.y(), z_g + r.z());
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d p = g_m + R * points_B_m_[i];
      const CanalLocation loc = canal.locate(p.head<2>(), hint);
      at[i] = Eigen::Vector3d(loc.station_m, loc.offset_m, p.z());
    }
  }

  // 2. The bed: the lowest point over the local depth.
  if (which[2]) {
    SurfaceClearance& bed = out.bed;
    const double uniform_depth = uniform_ ? canal.depth_m(s_g) : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double depth = uniform_ ? uniform_depth : canal.depth_m(at[i].x());
      const double gap = depth - at[i].z();
      if (gap < bed.distance_m) {
        bed.distance_m = gap;
        bed.hull_point_B_m = points_B_m_[i];
        bed.surface_station_m = at[i].x();
        bed.surface_offset_m = at[i].y();
        bed.surface_z_m = depth;
      }
    }
  }

  // 3. Each bank.
  for (int side_index = 0; side_index < 2; ++side_index) {
    if (!which[static_cast<std::size_t>(side_index)]) continue;
    const BankSide side = side_index == 0 ? BankSide::port : BankSide::starboard;
    const double sign = side == BankSide::port ? -1.0 : 1.0;
    const Bank g_bank = uniform_ ? Bank{} : bank_at(side, s_g);
    const Bank& bank = uniform_ ? banks_[static_cast<std::size_t>(side_index)] : g_bank;
    SurfaceClearance& result = side == BankSide::port ? out.port : out.starboard;
    double w_min = kInf, w_max = -kInf, z_min = kInf, z_max = -kInf;
    double* const w = section_w.data();
    double* const z = section_z.data();
    double* const lower = lower_bound.data();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d p(sign * at[i].y(), at[i].z());
      section[i] = p;
      w[i] = p.x(), z[i] = p.y();
      w_min = std::min(w_min, p.x()), w_max = std::max(w_max, p.x());
      z_min = std::min(z_min, p.y()), z_max = std::max(z_max, p.y());
      lower[i] = -kInf;
    }
    // Each point's lower bound: the largest over the solid's hull planes, plane by plane over all points (the
    // inner loop runs on packed doubles; the same values as a point-by-point loop).
    if (uniform_) {
      for (const Eigen::Vector3d& h : bank.hull_planes) {
        const double hw = h.x(), hz = h.y(), c = h.z();
        for (std::size_t i = 0; i < n; ++i) lower[i] = std::max(lower[i], hw * w[i] + hz * z[i] - c);
      }
    }
    // The point of the smallest bound is measured first; a point inside the solid's hull is always measured.
    std::size_t first = 0;
    double first_bound = kInf;
    for (std::size_t i = 0; i < n; ++i) {
      double v = lower[i];
      if (uniform_ && v <= 0.0) lower[i] = v = -kInf;
      if (v < first_bound) first_bound = v, first = i;
    }
    double best = kInf;
    std::size_t best_i = first;
    Eigen::Vector2d best_surface = Eigen::Vector2d::Zero();
    auto measure_point = [&](std::size_t i) {
      Eigen::Vector2d nearest;
      double d = bank_distance(bank, side, s_g, section[i], nearest);
      if (!uniform_) d = canal.bank_distance_m(side, at[i].x(), at[i].y(), at[i].z());
      d -= margin_along(points_B_m_[i].z() == keel_z_B_m_, section[i], nearest, d);
      if (d < best) best = d, best_i = i, best_surface = nearest;
    };
    measure_point(first);
    for (std::size_t i = 0; i < n; ++i) {
      if (i != first && lower[i] - margin_m_ < best) measure_point(i);
    }
    result.distance_m = best;
    result.hull_point_B_m = points_B_m_[best_i];
    result.surface_station_m = at[best_i].x();
    result.surface_offset_m = sign * best_surface.x();
    result.surface_z_m = best_surface.y();
    // The bank's convex corners against the hull's silhouette in the section plane.
    for (const Eigen::Vector2d& c : bank.corners) {
      const double dw = std::max({w_min - c.x(), c.x() - w_max, 0.0});
      const double dz = std::max({z_min - c.y(), c.y() - z_max, 0.0});
      if (std::hypot(dw, dz) - margin_m_ >= result.distance_m) continue;  // the silhouette's box is farther
      // The silhouette's nearest point (GJK on its support function); a corner inside it (a contact: rare)
      // gets its depth to the silhouette's boundary, from the silhouette's convex hull.
      const CloudNearest near = nearest_on_cloud_hull(c, PointCloud{section});
      double d = near.distance_m;
      std::size_t i = near.i, j = near.j;
      double t = near.t;
      if (near.inside) d = depth_in_hull(c, section, i, j, t);
      {
        const Eigen::Vector2d hull_point = (1 - t) * section[i] + t * section[j];
        const bool keel = points_B_m_[i].z() == keel_z_B_m_ && points_B_m_[j].z() == keel_z_B_m_;
        d -= margin_along(keel, hull_point, c, d);
      }
      if (d < result.distance_m) {
        result.distance_m = d;
        result.hull_point_B_m = (1 - t) * points_B_m_[i] + t * points_B_m_[j];
        result.surface_station_m = (1 - t) * at[i].x() + t * at[j].x();
        result.surface_offset_m = sign * c.x();
        result.surface_z_m = c.y();
      }
    }
  }
  return out;
}

}  // namespace engine
