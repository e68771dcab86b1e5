#include "time_optimal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mrtsltp/planner/position_source.hpp"

namespace mrtsltp::planner::testing {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One piece of the path, q(u) = a + b u + c u^2 for u in [0, 1]: a straight part (c = 0) or a
// transition curve (Bezier form: a = P0, b = 2 (P1 - P0), c = P0 - 2 P1 + P2).
struct Piece {
  Eigen::VectorXd a, b, c;
  bool curved = false;
  Eigen::VectorXd at(double u) const { return a + u * (b + u * c); }
  Eigen::VectorXd d1(double u) const { return b + 2 * u * c; }  // dq/du
};

std::vector<Piece> pieces_of(const BlendedPath& path) {
  const auto& p = path.points;
  std::vector<Piece> pieces;
  const std::size_t segments = p.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::VectorXd r = (p[i + 1] - p[i]).normalized();
    const double out = i > 0 ? path.leg_out[i - 1] : 0.0;  // corner i's leg on this segment
    const double in = i + 1 < segments ? path.leg_in[i] : 0.0;
    const double length = (p[i + 1] - p[i]).norm();
    const double straight = length - out - in;
    const Eigen::VectorXd from = p[i] + out * r, to = p[i + 1] - in * r;
    // Exactly along R_i (to - from would lose its direction when the straight part is a rounding
    // error long, and make a false sharp corner).
    if (straight > 1e-12 * length)
      pieces.push_back({from, straight * r, Eigen::VectorXd::Zero(r.size()), false});
    if (i + 1 < segments && (in > 0 || path.leg_out[i] > 0)) {
      const Eigen::VectorXd r_next = (p[i + 2] - p[i + 1]).normalized();
      const Eigen::VectorXd p0 = to, p1 = p[i + 1], p2 = p[i + 1] + path.leg_out[i] * r_next;
      pieces.push_back({p0, 2 * (p1 - p0), p0 - 2 * p1 + p2, true});
    }
  }
  return pieces;
}

// The phase-plane grid: arc length, q'(s), q''(s) and the cap on x = s-dot^2 at each point.
struct Grid {
  std::vector<double> s, cap;
  std::vector<Eigen::VectorXd> dq, ddq;
};

// Arc length of a piece between u0 and u1: 5-point Gauss-Legendre on |dq/du| (smooth between
// grid points: a cusp, where dq/du = 0, is always a grid point).
double arc_length(const Piece& piece, double u0, double u1) {
  static const double x[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                              0.2369268850561891, 0.2369268850561891};
  double sum = 0;
  for (int k = 0; k < 5; ++k)
    sum += w[k] * piece.d1(0.5 * (u0 + u1) + 0.5 * (u1 - u0) * x[k]).norm();
  return 0.5 * (u1 - u0) * sum;
}

Grid grid_of(const std::vector<Piece>& pieces, const Eigen::VectorXd& vmax, double step) {
  Grid g;
  double s = 0;
  Eigen::VectorXd previous_tangent;
  auto add_point = [&](const Piece& piece, double u, bool piece_start) {
    const Eigen::VectorXd d1 = piece.d1(u), d2 = 2 * piece.c;
    const double speed = d1.norm();  // ds/du
    double cap = kInfinity;
    Eigen::VectorXd dq, ddq;
    if (speed <= 1e-12 * (piece.b.norm() + piece.c.norm())) {
      // A cusp (a reversal's transition, or a leg of 0): the path turns back or starts here, and
      // only at rest (s-dot = 0) can the motion follow it.
      cap = 0;
      dq = d2.normalized();
      ddq = Eigen::VectorXd::Zero(d1.size());
    } else {
      dq = d1 / speed;                                 // q'(s)
      ddq = (d2 - dq.dot(d2) * dq) / (speed * speed);  // q''(s)
      for (Eigen::Index j = 0; j < vmax.size(); ++j) {
        if (dq[j] != 0)
          cap = std::min(cap, (vmax[j] / std::abs(dq[j])) * (vmax[j] / std::abs(dq[j])));
      }
    }
    // A sharp corner between pieces (no transition): passed at rest.
    if (piece_start && previous_tangent.size() > 0 && (dq - previous_tangent).norm() > 1e-9)
      cap = 0;
    g.s.push_back(s);
    g.dq.push_back(dq);
    g.ddq.push_back(ddq);
    g.cap.push_back(cap);
  };
  for (const Piece& piece : pieces) {
    const double length = arc_length(piece, 0, 1);
    const int n = std::max(16, static_cast<int>(std::ceil(length / step)));
    std::vector<double> us;
    for (int k = 0; k < n; ++k) us.push_back(static_cast<double>(k) / n);
    if (piece.curved) {
      // The point of slowest ds/du, where a reversal's cusp lies, is a grid point.
      const double cc = piece.c.squaredNorm();
      const double u_min = cc > 0 ? std::clamp(-piece.b.dot(piece.c) / (2 * cc), 0.0, 1.0) : 0.0;
      if (u_min > 0 && u_min < 1 && piece.d1(u_min).norm() <= 1e-12 * piece.b.norm()) {
        us.push_back(u_min);
        std::sort(us.begin(), us.end());
        us.erase(std::unique(us.begin(), us.end()), us.end());
      }
    }
    for (std::size_t k = 0; k < us.size(); ++k) {
      add_point(piece, us[k], k == 0);
      s += arc_length(piece, us[k], k + 1 < us.size() ? us[k + 1] : 1.0);
    }
    previous_tangent = piece.d1(1).normalized();
  }
  // The end, at rest.
  const Piece& last = pieces.back();
  g.s.push_back(s);
  g.dq.push_back(last.d1(1).normalized());
  g.ddq.push_back(Eigen::VectorXd::Zero(last.a.size()));
  g.cap.push_back(0);
  return g;
}

// The interval [lo, hi] of s-ddot allowed at grid point i for s-dot^2 = x (empty: lo > hi).
void acceleration_range(const Grid& g, std::size_t i, double x, const Eigen::VectorXd& amax,
                        double& lo, double& hi) {
  lo = -kInfinity;
  hi = kInfinity;
  for (Eigen::Index j = 0; j < amax.size(); ++j) {
    const double a = g.dq[i][j], b = g.ddq[i][j] * x;
    if (std::abs(a) < 1e-12) {
      if (std::abs(b) > amax[j]) lo = 1, hi = 0;
      continue;
    }
    const double u1 = (-amax[j] - b) / a, u2 = (amax[j] - b) / a;
    lo = std::max(lo, std::min(u1, u2));
    hi = std::min(hi, std::max(u1, u2));
  }
}

double distance_to_piece(const Piece& piece, const Eigen::VectorXd& x) {
  if (!piece.curved) {
    const double u = std::clamp((x - piece.a).dot(piece.b) / piece.b.squaredNorm(), 0.0, 1.0);
    return (piece.at(u) - x).norm();
  }
  // The nearest point: the best of a coarse scan, refined by Newton steps on |q(u) - x|^2.
  double best_u = 0, best = kInfinity;
  for (int k = 0; k <= 32; ++k) {
    const double d = (piece.at(k / 32.0) - x).squaredNorm();
    if (d < best) best = d, best_u = k / 32.0;
  }
  double u = best_u;
  for (int it = 0; it < 20; ++it) {
    const Eigen::VectorXd e = piece.at(u) - x, d1 = piece.d1(u);
    const double f1 = e.dot(d1), f2 = d1.squaredNorm() + e.dot(2 * piece.c);
    if (!(f2 > 0)) break;
    u = std::clamp(u - f1 / f2, 0.0, 1.0);
  }
  return std::min((piece.at(u) - x).norm(), std::sqrt(best));
}

}  // namespace

double time_optimal_duration(const BlendedPath& path, const Eigen::VectorXd& vmax,
                             const Eigen::VectorXd& amax, double grid_step) {
  const Grid g = grid_of(pieces_of(path), vmax, grid_step);
  const std::size_t n = g.s.size();
  // Backward: X_i, the largest x_i from which some x_{i+1} in [0, X_{i+1}] is reachable.
  std::vector<double> upper(n, 0.0);
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = g.s[i + 1] - g.s[i];
    auto feasible = [&](double x) {
      double ulo, uhi;
      acceleration_range(g, i, x, amax, ulo, uhi);
      ulo = std::max(ulo, -x / (2 * ds));
      uhi = std::min(uhi, (upper[i + 1] - x) / (2 * ds));
      return ulo <= uhi;
    };
    double lo = 0, hi = g.cap[i];
    if (feasible(hi)) {
      upper[i] = hi;
      continue;
    }
    for (int it = 0; it < 100 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid) ? lo : hi) = mid;
    }
    upper[i] = lo;
  }
  // Forward: from rest, the largest acceleration that stays within the controllable set.
  double x = 0, time = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double ds = g.s[i + 1] - g.s[i];
    double ulo, uhi;
    acceleration_range(g, i, x, amax, ulo, uhi);
    uhi = std::min(uhi, (upper[i + 1] - x) / (2 * ds));
    const double next = std::clamp(x + 2 * std::max(uhi, ulo) * ds, 0.0, upper[i + 1]);
    if (ds > 0) time += 2 * ds / (std::sqrt(x) + std::sqrt(next));
    x = next;
  }
  return time;
}

double max_corner_deviation(const BlendedPath& path) {
  double deviation = 0;
  for (const Piece& piece : pieces_of(path)) {
    // A transition's control point P1 = a + b / 2 is its corner point.
    if (piece.curved)
      deviation = std::max(deviation, distance_to_piece(piece, piece.a + 0.5 * piece.b));
  }
  return deviation;
}

BlendedPath widened(const BlendedPath& path, double deviation) {
  BlendedPath wide = path;
  const auto& p = path.points;
  for (std::size_t c = 0; c + 2 < p.size(); ++c) {
    const double in = (p[c + 1] - p[c]).norm(), out = (p[c + 2] - p[c + 1]).norm();
    const double dr = ((p[c + 2] - p[c + 1]) / out - (p[c + 1] - p[c]) / in).norm();
    const double leg = dr > 0 ? std::min(4 * deviation / dr, 0.5 * std::min(in, out)) : 0.0;
    wide.leg_in[c] = wide.leg_out[c] = leg;
  }
  return wide;
}

double distance_from_path(const BlendedPath& path, const std::vector<Eigen::VectorXd>& samples) {
  const std::vector<Piece> pieces = pieces_of(path);
  // Samples advance along the pieces; a sample is matched to the first piece from the current one
  // on that contains it (a path that comes back along itself has several).
  constexpr std::size_t kAhead = 64;
  std::size_t current = 0;
  double worst = 0;
  for (const Eigen::VectorXd& x : samples) {
    const double tolerance = 1e-9 * (1 + x.cwiseAbs().maxCoeff());
    double best = kInfinity;
    std::size_t best_piece = current;
    for (std::size_t k = current; k < std::min(pieces.size(), current + kAhead); ++k) {
      const double d = distance_to_piece(pieces[k], x);
      if (d < best) best = d, best_piece = k;
      if (d <= tolerance) break;
    }
    current = best_piece;
    worst = std::max(worst, best);
  }
  return worst;
}

namespace {

class TraceCollector : public TransitionObserver {
 public:
  explicit TraceCollector(BlendedPath& path) : path_(path) {}
  void transition_begun(const TransitionTrace& trace) override {
    const auto c = static_cast<std::size_t>(trace.segment);
    if (c >= path_.leg_in.size()) return;
    path_.leg_in[c] = trace.leg_in;
    path_.leg_out[c] = trace.leg_out;
  }

 private:
  BlendedPath& path_;
};

}  // namespace

TracedRun plan_and_trace(const AxisLimits& limits, const PlannerOptions& options,
                         const std::vector<Eigen::VectorXd>& points) {
  TracedRun run;
  for (const Eigen::VectorXd& q : points) {
    if (run.path.points.empty() || !is_repeated_point(q, run.path.points.back()))
      run.path.points.push_back(q);
  }
  const std::size_t corners = run.path.points.size() >= 2 ? run.path.points.size() - 2 : 0;
  run.path.leg_in.assign(corners, 0.0);
  run.path.leg_out.assign(corners, 0.0);

  RealtimePlanner planner(limits, options, points.front());
  TraceCollector collector(run.path);
  planner.set_transition_observer(&collector);
  Waypoints waypoints{points, {}, {}};
  WaypointSource source(waypoints);
  Eigen::VectorXd q(limits.axes());
  PlannerStatus status;
  do {
    fill_window(planner, source);
    status = planner.next_sample(q);
    run.samples.push_back(q);
  } while (status != PlannerStatus::Finished);
  std::size_t end = run.samples.size() - 1;
  while (end > 0 && run.samples[end - 1] == run.samples.back()) --end;
  run.duration = static_cast<double>(end) * options.period;
  return run;
}

}  // namespace mrtsltp::planner::testing
