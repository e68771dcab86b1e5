// The geometric blend (Blend::Geometric, docs/planner.md "Blends"): at each corner the paper's
// quadratic transition curve, but with legs set by the geometry alone, and traversed with a speed
// that changes inside it.
//
// The curve. Around the corner point q_c between directions r0 = R_i and r1 = R_{i+1}, with
// dR = r1 - r0 and the leg l (describe_corner: half the shorter segment, or less under a corner
// tolerance, as the paper's bound L_s <= min(L_i, L_{i+1}) / 2 and deviation l ||dR|| / 4):
//   q(u) = q_c + l r0 (2u - 1) + l dR u^2,   0 <= u <= 1                              (G1)
//   q_u = 2 l g(u),  g(u) = r0 + dR u  (so |g| = 1 at both ends),   q_uu = 2 l dR
// It is the paper's parabola of eq. 23 with L_s = l (the quadratic Bezier with control points
// q_c - l r0, q_c, q_c + l r1): the same curve, but its size no longer depends on the speed.
//
// The traversal. The curve is cut at u_m = m / M (M = kBlendPieces) into pieces; on each piece the
// squared parameter rate z = u-dot^2 is linear in u, i.e. u-ddot is constant:
//   u-ddot = (z_b - z_a) / (2 du)  on [u_a, u_b], du = 1 / M.                          (G2)
// In the unit y = 4 l^2 z (at both ends of the curve y is the squared path speed, since |q_u| = 2 l
// there) the acceleration q_u u-ddot + q_uu u-dot^2 is
//   a(u) = [ g(u) (y_b - y_a) M / 4 + dR y(u) / 2 ] / l,                               (G3)
// linear in u on the piece (g and y both are), so |a_j| <= A_max^j on the whole piece holds iff it
// holds at its two ends: four half-planes per axis in (y_a, y_b), through the origin's
// neighbourhood (the right-hand side is l A_max^j >= 0):
//   |(dR_j / 2 - k_a) y_a + k_a y_b| <= l A_max^j,   k_a = g_j(u_a) M / 4,
//   |-k_b y_a + (k_b + dR_j / 2) y_b| <= l A_max^j,  k_b = g_j(u_b) M / 4.
// So every constraint of the plan stays linear in squared speeds, as for the straight parts
// (lookahead.hpp), now with a chain of knots y_0 .. y_M per corner instead of one w = v_t^2.
// Velocity: the path velocity is g(u) sqrt(y(u)); on a piece |g_j| is at most its larger end value
// (g is linear) and y at most its larger knot, so knot m within V_max^j^2 / G_jm^2, G_jm the
// largest |g_j| at u_{m-1}, u_m, u_{m+1}, keeps |v_j| <= V_max^j on both pieces beside it. At
// the curve's ends this includes the segments' V_max,i (eq. 3; G >= |R_ij|). The feeds cap the
// path speed |g| sqrt(y) <= sqrt(y) (|g| <= 1, a mean of unit vectors): the knots within the
// feeds' cap of both segments, as the paper's v_t (2.3).
// Duration of a piece: integral of du / u-dot = 4 l du / (sqrt(y_a) + sqrt(y_b)).
// All of this holds for pieces of any length du: a traversal re-planned from rest at u_start
// (after a stop inside the curve) cuts [u_start, 1] into M pieces, with 1 / (4 du) for M / 4.
// The paper's blend is the case y_0 = .. = y_M = v_t^2 with l = c v_t^2: then u-ddot = 0 and
// (G3) is the constant dR v_t^2 / (2 l) = A_t of eq. 4.
//
// The passes. Reverse (2.4): from a bound on y_M, the largest y_m from which some y_{m+1} within
// its bound is reachable is, piece by piece, a two-variable linear program (largest_start), whose
// value each corner has in closed form (BlendReach); the set of such y_m is an interval [0, U_m],
// monotone in the bound at the end, so the sliding window stays safe as for the paper's blend.
// Forward (2.5): from the y_0 reached, each knot takes the largest value its piece allows within
// its bound.
#pragma once

#include <Eigen/Core>

#include "mrtsltp/planner/limits.hpp"
#include "segment.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

inline constexpr int kBlendPieces = 4;

// The knots y_0 .. y_M of one traversal (squared path speed at y_0 and y_M), at
// u_m = u_start + (1 - u_start) m / M: u_start is 0 but for a traversal re-planned from rest
// inside the curve (a resume after a stop there).
struct BlendKnots {
  double u_start = 0;
  double y[kBlendPieces + 1] = {};
  double u(int m) const { return u_start + (1 - u_start) * m / kBlendPieces; }
  // The knot where the traversal comes to rest before the curve's end and stays (knots planned
  // under a stop), or M. A single knot at rest is passed through (both pieces beside it last a
  // finite time: a cusp-like corner the axes bring to rest).
  int last() const {
    for (int m = 1; m < kBlendPieces; ++m)
      if (y[m] == 0 && y[m + 1] == 0) return m;
    return kBlendPieces;
  }
};

// The caps on the knots under the operator's commands (SpeedCaps): the feeds' cap on the path
// speed^2 of both segments, and the factor on the axes' V_max^2 (min(1, F)^2; 0 for a stop).
struct KnotCaps {
  double path_speed_sq;
  double velocity_scale_sq;
};

// A concave, increasing, piecewise-linear function of b >= 0 by at most kPoints breakpoints,
// added from left to right, and after the last one the line it ends on. When one more is added
// to a full set, the interior breakpoint that stands least above the chord of its neighbours is
// dropped: the chord lies below a concave function, so the polyline stays a lower bound of it,
// concave and increasing, and exact at its first and last breakpoints and beyond.
class ConcavePolyline {
 public:
  static constexpr int kPoints = 5;
  bool empty() const { return points_ == 0; }
  bool exact() const { return exact_; }
  void clear() {
    points_ = 0;
    exact_ = true;
  }
  // At b, above the last breakpoint; the last one's slope is set by end_with_slope.
  void add(double b, double value);
  void end_with_slope(double slope) { last_slope_ = slope; }
  double at(double b) const;  // b >= 0, the polyline not empty

 private:
  int points_ = 0;
  bool exact_ = true;
  double b_[kPoints] = {}, value_[kPoints] = {};
  double last_slope_ = 0;
};

// The reverse step through a whole blend, in closed form: the largest entry y_0 from which the
// curve can be traversed with every knot within the caps and y_M <= X. Piece m's step from a bound
// b on y_{m+1} (GeometricBlend::largest_start) is
//   U_m(b) = min(cap_m, R_m, E_m(b)).
// A y_a is allowed iff some y_b in [0, b] lies between the highest lower bound on y_b and the
// lowest upper one; that splits into conditions on y_a alone, which hold on an interval [0, R_m]
// (lower bounds <= upper bounds, upper bounds >= 0, the half-planes on y_a alone: concave tests
// that 0 passes), and "every lower bound is <= b". A lower bound from p y_a + q y_b <= c with
// q < 0 is <= b iff y_a <= (c - q b) / p when p > 0 (and always when p <= 0, as c >= 0), so
//   E_m(b) = min over those half-planes of (c - q b) / p,
// a lower envelope of increasing lines: concave, increasing and piecewise linear. R_m, E_m and
// the axes' velocity caps depend on the geometry alone, so each corner computes them once; the
// operator's commands enter only through cap_m = min(feed cap, F^2 V-cap_m), and
//   U_0(X) = U_0(U_1(U_2(U_3(min(X, cap_M))))),
// a few multiply-adds per piece instead of four linear programs. Each E_m is kept as its
// breakpoints over the bounds b that can reach it (up to where it reaches R_m), and beyond the
// last one the line it ends on (ConcavePolyline): exact, but for envelopes with more breakpoints
// than it keeps, where the step is lower than the exact one, never above it, and still monotone
// in X (lookahead.hpp: the sliding window's safety needs no more).
class BlendReach {
 public:
  double entry_bound(const KnotCaps& caps, double exit_bound) const;
  // The bound on every knot, U_M .. U_0, from exit_bound (bounds[0] is entry_bound).
  void knot_bounds(const KnotCaps& caps, double exit_bound,
                   double (&bounds)[kBlendPieces + 1]) const;
  // False when an envelope had more breakpoints than ConcavePolyline keeps: entry_bound is then
  // below the linear programs' value near the dropped ones (5 is the most seen on the random
  // corners of the tests, of 1 to 32 axes, and on dense curves).
  bool exact() const;

 private:
  friend class GeometricBlend;
  struct Piece {
    double velocity_cap = 0;   // the axes' cap on its first knot at F = 1 (V_max^j^2 / G_jm^2)
    double reach = 0;          // R_m (within velocity_cap)
    ConcavePolyline envelope;  // E_m (empty: no lower bound binds, E_m = infinity)
  };
  Piece pieces_[kBlendPieces];
  double exit_velocity_cap_ = 0;  // the axes' cap on knot M at F = 1
};

// The blend at the corner at the end of `in` (a view: nothing is copied or allocated).
class GeometricBlend {
 public:
  GeometricBlend(const Segment& in, const Corner& corner, const AxisLimits& limits)
      : in_(in), corner_(corner), limits_(limits) {}

  double leg() const { return corner_.leg; }
  // The reverse step through this blend (BlendReach::entry_bound: U_0 from the bound on y_M).
  BlendReach reach() const;
  // The knots from the entry y_0 = entry: each the largest its piece allows within its bound (U_m
  // of the reverse step, by `reach`, this blend's). When the entry is above U_0 (a command
  // lowered the caps; a stop's caps are 0), each knot takes the lowest value its piece allows,
  // braking as hard as the axes let it, and the traversal ends at the first knot at rest.
  BlendKnots plan(double entry, const KnotCaps& caps, double exit_bound,
                  const BlendReach& reach) const;
  // The same for a traversal from rest at u_start (a resume after a stop inside the curve), whose
  // pieces are not the whole curve's: its bounds by the pieces' linear programs.
  BlendKnots plan_from_rest(double u_start, const KnotCaps& caps, double exit_bound) const;

  // The traversal with those knots: its duration, and at time tau in [0, duration] its parameter
  // u, u-dot and u-ddot; the position (G1), and one axis's velocity and acceleration.
  struct State {
    double u, rate, rate_change;  // u, u-dot, u-ddot
  };
  double duration(const BlendKnots& knots) const;
  State state_at(const BlendKnots& knots, double tau) const;
  void position(const Eigen::Ref<const Eigen::VectorXd>& corner_point, const State& s,
                Eigen::Ref<Eigen::VectorXd> out) const;
  double axis_velocity(const State& s, Eigen::Index j) const;
  double axis_acceleration(const State& s, Eigen::Index j) const;
  // The path speed |q_u| u-dot.
  double path_speed(const State& s) const;

 private:
  double dr(Eigen::Index j) const { return corner_.accel_direction[j] * corner_.dr_norm; }
  // The cap on knot m of the knots at `at`, and the axes' part of it (at F = 1).
  double knot_cap(const BlendKnots& at, int m, const KnotCaps& caps) const;
  double velocity_cap(const BlendKnots& at, int m) const;
  // E_m of piece m of the whole curve (BlendReach) over bounds in [0, largest_bound], up to where
  // it reaches `reach`.
  void lower_envelope(int m, double largest_bound, double reach, ConcavePolyline& envelope) const;
  double piece_duration(const BlendKnots& knots, int m) const;
  // The knots after knots.y[0], within `bounds` (plan).
  void plan_forward(BlendKnots& knots, const double (&bounds)[kBlendPieces + 1]) const;
  // The largest y_a <= cap_a of piece m for which some y_b in [0, bound_b] is allowed.
  double largest_start(const BlendKnots& at, int m, double cap_a, double bound_b) const;
  // The interval [lo, hi] of y_b that piece m allows from y_a (lo > hi: none), and the
  // coefficients of y_b in the half-planes that set them (0 for y_b >= 0 and no upper bound).
  struct Ends {
    double lo, hi, lo_weight, hi_weight;
  };
  Ends allowed_ends(const BlendKnots& at, int m, double y_a) const;
  // The half-planes of piece m, passed to take(p, q, c).
  template <typename Take>
  void for_each_half_plane(const BlendKnots& at, int m, Take take) const;

  const Segment& in_;
  const Corner& corner_;
  const AxisLimits& limits_;
};

}  // namespace mrtsltp::planner
