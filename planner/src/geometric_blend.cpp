#include "geometric_blend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrtsltp::planner {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One linear bound y_b >= (or <=) alpha + beta y_a of a piece's constraint p y_a + q y_b <= c.
struct Line {
  double alpha, beta;
  double at(double y) const { return alpha + beta * y; }
};

}  // namespace

// The four half-planes of (G3) for every axis on piece m.
template <typename Take>
void GeometricBlend::for_each_half_plane(const BlendKnots& at, int m, Take take) const {
  const double u_a = at.u(m), u_b = at.u(m + 1);
  const double scale = 1 / (4 * (u_b - u_a));  // M / 4 for the whole curve
  // Where an axis's velocity or acceleration passes 0 at a knot (a symmetric corner's middle),
  // the coefficient of y_b is 0 up to rounding, and a bound on y_b divided by it would be
  // rounding amplified: such a half-plane is one on y_a alone. The coefficients are of order 1
  // (|g| <= 1, |dR| <= 2, du = 1 / M), so the term dropped is within 1e-12 of the constraint's
  // scale.
  auto on_end = [](double q) { return std::abs(q) <= 1e-12 ? 0.0 : q; };
  for (Eigen::Index j = 0; j < in_.direction.size(); ++j) {
    const double k_a = (in_.direction[j] + dr(j) * u_a) * scale;
    const double k_b = (in_.direction[j] + dr(j) * u_b) * scale;
    const double half_dr = dr(j) / 2;
    const double c = leg() * limits_.max_acceleration[j];
    take(half_dr - k_a, on_end(k_a), c);
    take(k_a - half_dr, on_end(-k_a), c);
    take(-k_b, on_end(k_b + half_dr), c);
    take(k_b, on_end(-(k_b + half_dr)), c);
  }
}

GeometricBlend::Ends GeometricBlend::allowed_ends(const BlendKnots& at, int m, double y_a) const {
  Ends ends{0, kInfinity, 0, 0};
  for_each_half_plane(at, m, [&](double p, double q, double c) {
    const double y = (c - p * y_a) / q;
    if (q > 0 && y < ends.hi) ends.hi = y, ends.hi_weight = q;
    if (q < 0 && y > ends.lo) ends.lo = y, ends.lo_weight = -q;
  });
  return ends;
}

// The feasible y_a are those where the highest lower bound on y_b is at most the lowest upper
// bound: g(y) = min upper(y) - max lower(y) >= 0, a concave piecewise-linear g with g(0) >= 0
// (every right-hand side is >= 0), so the set is [0, U]. From y = cap_a, while g(y) < 0, jump to
// where the two bounds active at y cross: a concave g lies below each of its pieces, so that root
// is still >= U and strictly below y; the active pieces are finitely many, so this ends at U.
double GeometricBlend::largest_start(const BlendKnots& at, int m, double cap_a,
                                     double bound_b) const {
  double y = cap_a;
  for_each_half_plane(at, m, [&](double p, double q, double c) {
    if (q == 0 && p > 0) y = std::min(y, c / p);  // on y_a alone
  });
  for (int iteration = 0; iteration < 64 && y > 0; ++iteration) {
    Line lower{0, 0}, upper{bound_b, 0};  // y_b >= 0 and y_b <= bound_b
    double lower_value = 0, upper_value = bound_b;
    for_each_half_plane(at, m, [&](double p, double q, double c) {
      if (q == 0) return;
      const Line line{c / q, -p / q};
      const double value = line.at(y);
      if (q > 0 && value < upper_value) {
        upper = line;
        upper_value = value;
      } else if (q < 0 && value > lower_value) {
        lower = line;
        lower_value = value;
      }
    });
    if (lower_value <= upper_value) return y;
    const double crossing = (upper.alpha - lower.alpha) / (lower.beta - upper.beta);
    if (!(crossing < y)) return y;  // no progress left, by rounding
    y = std::max(crossing, 0.0);
  }
  return std::max(y, 0.0);
}

double GeometricBlend::knot_cap(const BlendKnots& at, int m, const KnotCaps& caps) const {
  return std::min(caps.path_speed_sq, caps.velocity_scale_sq * velocity_cap(at, m));
}

double GeometricBlend::velocity_cap(const BlendKnots& at, int m) const {
  double axes = kInfinity;
  for (Eigen::Index j = 0; j < in_.direction.size(); ++j) {
    double largest = 0;  // G_jm
    for (const int n : {std::max(m - 1, 0), m, std::min(m + 1, kBlendPieces)})
      largest = std::max(largest, std::abs(in_.direction[j] + dr(j) * at.u(n)));
    if (largest > 0) {
      const double v = limits_.max_velocity[j] / largest;
      axes = std::min(axes, v * v);
    }
  }
  return axes;
}

void ConcavePolyline::add(double b, double value) {
  if (points_ == kPoints) {
    exact_ = false;
    int drop = 1;
    double least = std::numeric_limits<double>::infinity();
    for (int i = 1; i < points_; ++i) {
      const double b0 = b_[i - 1], v0 = value_[i - 1];
      const double b1 = i + 1 < points_ ? b_[i + 1] : b;
      const double v1 = i + 1 < points_ ? value_[i + 1] : value;
      const double above_chord = value_[i] - (v0 + (v1 - v0) * (b_[i] - b0) / (b1 - b0));
      if (above_chord < least) least = above_chord, drop = i;
    }
    for (int i = drop; i + 1 < points_; ++i) b_[i] = b_[i + 1], value_[i] = value_[i + 1];
    --points_;
  }
  b_[points_] = b;
  value_[points_] = value;
  ++points_;
}

double ConcavePolyline::at(double b) const {
  int i = points_ - 1;
  while (i > 0 && b < b_[i]) --i;
  const double slope =
      i + 1 < points_ ? (value_[i + 1] - value_[i]) / (b_[i + 1] - b_[i]) : last_slope_;
  return value_[i] + slope * (b - b_[i]);
}

// The lower envelope of the lines (c - q b) / p (BlendReach), walked from b = 0: at each
// breakpoint the line that takes over is the one with a smaller slope that meets the current one
// first. It ends at largest_bound, or where the current line reaches `reach` (above which the step
// is R_m whatever E_m is). One pass over the lines per breakpoint.
void GeometricBlend::lower_envelope(int m, double largest_bound, double reach,
                                    ConcavePolyline& envelope) const {
  // The lines, once: two lower bounds per axis at most.
  double at_zero[2 * kMaxAxes], slopes[2 * kMaxAxes];
  int lines = 0;
  for_each_half_plane(BlendKnots{}, m, [&](double p, double q, double c) {
    if (!(q < 0 && p > 0)) return;
    at_zero[lines] = c / p;
    slopes[lines] = -q / p;
    ++lines;
  });
  double slope = 0, value = kInfinity;  // the current line: its value at b, and its slope
  for (int i = 0; i < lines; ++i) {
    if (at_zero[i] < value || (at_zero[i] == value && slopes[i] < slope))
      value = at_zero[i], slope = slopes[i];
  }
  envelope.clear();
  if (value == kInfinity) return;  // no lower bound on y_b binds: E_m = infinity
  double b = 0;
  envelope.add(0, value);
  while (true) {
    const double end =
        slope > 0 ? std::min(largest_bound, b + (reach - value) / slope) : largest_bound;
    double next = kInfinity, next_slope = slope;
    for (int i = 0; i < lines; ++i) {
      if (!(slopes[i] < slope)) continue;
      // Where it meets the current line; at b already when it is there (or below it, by
      // rounding). Each step takes a smaller slope, so the walk ends.
      const double meets =
          b + std::max(at_zero[i] + slopes[i] * b - value, 0.0) / (slope - slopes[i]);
      if (meets < next || (meets == next && slopes[i] < next_slope))
        next = meets, next_slope = slopes[i];
    }
    if (!(next < end)) break;
    if (next > b) {
      value += slope * (next - b);
      b = next;
      envelope.add(b, value);
    }
    slope = next_slope;
  }
  envelope.end_with_slope(slope);
}

BlendReach GeometricBlend::reach() const {
  const BlendKnots whole;
  BlendReach reach;
  reach.exit_velocity_cap_ = velocity_cap(whole, kBlendPieces);
  double largest_bound = reach.exit_velocity_cap_;  // on the knot after piece m
  for (int m = kBlendPieces - 1; m >= 0; --m) {
    BlendReach::Piece& piece = reach.pieces_[m];
    piece.velocity_cap = velocity_cap(whole, m);
    if (leg() == 0) {  // collinear: no curve, the step is the identity within the caps
      piece.reach = kInfinity;
      piece.envelope.clear();
      piece.envelope.add(0, 0);
      piece.envelope.end_with_slope(1);
      continue;
    }
    piece.reach = largest_start(whole, m, piece.velocity_cap, kInfinity);
    lower_envelope(m, largest_bound, piece.reach, piece.envelope);
    largest_bound = std::min(piece.velocity_cap, piece.reach);
  }
  return reach;
}

bool BlendReach::exact() const {
  for (const Piece& piece : pieces_)
    if (!piece.envelope.exact()) return false;
  return true;
}

void BlendReach::knot_bounds(const KnotCaps& caps, double exit_bound,
                             double (&bounds)[kBlendPieces + 1]) const {
  auto cap = [&caps](double velocity_cap) {
    return std::min(caps.path_speed_sq, caps.velocity_scale_sq * velocity_cap);
  };
  bounds[kBlendPieces] = std::min(exit_bound, cap(exit_velocity_cap_));
  for (int m = kBlendPieces - 1; m >= 0; --m) {
    const Piece& piece = pieces_[m];
    const double envelope = piece.envelope.empty() ? kInfinity : piece.envelope.at(bounds[m + 1]);
    bounds[m] = std::min({cap(piece.velocity_cap), piece.reach, envelope});
  }
}

double BlendReach::entry_bound(const KnotCaps& caps, double exit_bound) const {
  double bounds[kBlendPieces + 1];
  knot_bounds(caps, exit_bound, bounds);
  return bounds[0];
}

BlendKnots GeometricBlend::plan(double entry, const KnotCaps& caps, double exit_bound,
                                const BlendReach& reach) const {
  BlendKnots knots;
  if (leg() == 0) {
    for (double& y : knots.y) y = entry;
    return knots;
  }
  double bounds[kBlendPieces + 1];
  reach.knot_bounds(caps, exit_bound, bounds);
  knots.y[0] = entry;
  plan_forward(knots, bounds);
  return knots;
}

BlendKnots GeometricBlend::plan_from_rest(double u_start, const KnotCaps& caps,
                                          double exit_bound) const {
  BlendKnots knots;
  knots.u_start = u_start;
  if (leg() == 0) return knots;
  double bounds[kBlendPieces + 1];
  bounds[kBlendPieces] = std::min(knot_cap(knots, kBlendPieces, caps), exit_bound);
  for (int m = kBlendPieces - 1; m >= 1; --m)
    bounds[m] = largest_start(knots, m, knot_cap(knots, m, caps), bounds[m + 1]);
  plan_forward(knots, bounds);  // bounds[0] is not read: the entry is at rest
  return knots;
}

void GeometricBlend::plan_forward(BlendKnots& knots,
                                  const double (&bounds)[kBlendPieces + 1]) const {
  for (int m = 0; m < kBlendPieces; ++m) {
    const Ends ends = allowed_ends(knots, m, knots.y[m]);
    const double lo = ends.lo, hi = ends.hi;
    // The largest allowed within the bound; below the lowest allowed, that one (braking as hard as
    // the axes let it). Lower above upper happens only by rounding, or from an entry no plan
    // within the limits reaches. Rounding is amplified where a bound comes from a half-plane with
    // a small coefficient of y_b (an axis whose velocity passes 0 near the knot), but so little
    // of it reaches that axis's acceleration: the two accelerations are broken alike when each
    // excess is weighted by its coefficient. Never below 0, which rounding can reach where a
    // piece must slow the parameter to rest; every bound inside the curve is > 0 unless the caps
    // are (a stop), so a knot at rest inside it is where a stop ends the traversal (last()).
    double y =
        lo <= hi ? std::clamp(bounds[m + 1], lo, hi)
                 : (ends.lo_weight * lo + ends.hi_weight * hi) / (ends.lo_weight + ends.hi_weight);
    // An entry at its bound (largest_start) reaches the next bound only up to rounding: a lowest
    // value above the bound by a rounding relative to the speeds is the bound (a knot planned at
    // rest stays exactly at rest).
    if (bounds[m + 1] < lo && lo - bounds[m + 1] <= 1e-12 * (knots.y[m] + lo)) y = bounds[m + 1];
    knots.y[m + 1] = std::max(y, 0.0);
  }
}

double GeometricBlend::piece_duration(const BlendKnots& knots, int m) const {
  const double mean_twice = std::sqrt(knots.y[m]) + std::sqrt(knots.y[m + 1]);
  return mean_twice > 0 ? 4 * leg() * (knots.u(m + 1) - knots.u(m)) / mean_twice : 0.0;
}

double GeometricBlend::duration(const BlendKnots& knots) const {
  if (leg() == 0) return 0;
  double total = 0;
  for (int m = 0; m < knots.last(); ++m) total += piece_duration(knots, m);
  return total;
}

GeometricBlend::State GeometricBlend::state_at(const BlendKnots& knots, double tau) const {
  const double l = leg();
  const int last = knots.last();
  int m = 0;
  double start = 0;
  for (; m < last - 1; ++m) {
    const double piece = piece_duration(knots, m);
    if (tau < start + piece) break;
    start += piece;
  }
  const double t = std::clamp(tau - start, 0.0, piece_duration(knots, m));
  const double y_a = knots.y[m], y_b = knots.y[m + 1];
  const double u_a = knots.u(m), u_b = knots.u(m + 1);
  const double rate_a = std::sqrt(y_a) / (2 * l);                      // sqrt(z_a)
  const double rate_change = (y_b - y_a) / (8 * l * l * (u_b - u_a));  // (G2)
  const double u = std::clamp(u_a + rate_a * t + 0.5 * rate_change * t * t, u_a, u_b);
  return {u, std::max(rate_a + rate_change * t, 0.0), rate_change};
}

void GeometricBlend::position(const Eigen::Ref<const Eigen::VectorXd>& corner_point, const State& s,
                              Eigen::Ref<Eigen::VectorXd> out) const {
  const double l = leg();
  // (G1) with dR = dDR ||dR||.
  out = corner_point + in_.direction * (l * (2 * s.u - 1)) +
        corner_.accel_direction * (corner_.dr_norm * l * s.u * s.u);
}

double GeometricBlend::axis_velocity(const State& s, Eigen::Index j) const {
  return 2 * leg() * (in_.direction[j] + dr(j) * s.u) * s.rate;
}

double GeometricBlend::axis_acceleration(const State& s, Eigen::Index j) const {
  return 2 * leg() * ((in_.direction[j] + dr(j) * s.u) * s.rate_change + dr(j) * s.rate * s.rate);
}

double GeometricBlend::path_speed(const State& s) const {
  double g_sq = 0;
  for (Eigen::Index j = 0; j < in_.direction.size(); ++j) {
    const double g = in_.direction[j] + dr(j) * s.u;
    g_sq += g * g;
  }
  return 2 * leg() * std::sqrt(g_sq) * s.rate;
}

}  // namespace mrtsltp::planner
