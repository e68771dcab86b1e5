#include "trajectory_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mrtsltp::planner::testing {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Allocation-free (b - a stays an expression): the soak calls this for every sample.
double distance_to_segment(const Eigen::VectorXd& p, const Eigen::VectorXd& a,
                           const Eigen::VectorXd& b, double* parameter) {
  const auto ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  if (parameter) *parameter = t;
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<Eigen::VectorXd> distinct_points(const std::vector<Eigen::VectorXd>& points) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& p : points) {
    if (out.empty()) {
      out.push_back(p);
      continue;
    }
    const double scale = 1 + std::max(p.cwiseAbs().maxCoeff(), out.back().cwiseAbs().maxCoeff());
    if ((p - out.back()).norm() > 1e-12 * scale) out.push_back(p);
  }
  // The trajectory must end exactly at the last position given, even a repeat of the one before.
  if (!points.empty()) out.back() = points.back();
  return out;
}

CheckResult check_trajectory(const CheckInput& in, const std::vector<Eigen::VectorXd>& q) {
  CheckResult r;
  auto fail = [&r](const std::string& what) {
    if (r.failures.size() < 10) r.failures.push_back(what);
  };
  const auto& poly = in.polyline;
  const int segments = static_cast<int>(poly.size()) - 1;
  if (q.size() < 2) {
    fail("fewer than 2 samples");
    return r;
  }
  // Rounding allowance of the finite differences: a few ulps of the largest coordinate.
  double scale = 1;
  for (const auto& p : poly) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double T = in.period;
  const double pos_round = 8 * kEps * scale;
  Eigen::VectorXd v(q.front().size()), a(q.front().size());  // reused: no allocation per sample
  for (std::size_t k = 0; k + 1 < q.size(); ++k) {
    v.noalias() = (q[k + 1] - q[k]) / T;
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      const double ratio = std::abs(v[j]) / in.max_velocity[j];
      r.max_velocity_ratio = std::max(r.max_velocity_ratio, ratio);
      if (std::abs(v[j]) > in.max_velocity[j] * (1 + 1e-9) + pos_round / T) {
        std::ostringstream s;
        s << "velocity of axis " << j + 1 << " at sample " << k << " is " << v[j] << " > "
          << in.max_velocity[j];
        fail(s.str());
      }
    }
    if (k == 0) continue;
    a.noalias() = (q[k + 1] - 2 * q[k] + q[k - 1]) / (T * T);
    for (Eigen::Index j = 0; j < a.size(); ++j) {
      const double ratio = std::abs(a[j]) / in.max_acceleration[j];
      r.max_acceleration_ratio = std::max(r.max_acceleration_ratio, ratio);
      if (std::abs(a[j]) > in.max_acceleration[j] * (1 + 1e-9) + 4 * pos_round / (T * T)) {
        std::ostringstream s;
        s << "acceleration of axis " << j + 1 << " at sample " << k << " is " << a[j] << " > "
          << in.max_acceleration[j];
        fail(s.str());
      }
    }
  }
  if (q.front() != poly.front()) fail("the first sample is not the first position");
  if (q.back() != poly.back() && !in.ends_stopped) {
    std::ostringstream s;
    s << "the last sample is not exactly the last position (off by "
      << (q.back() - poly.back()).norm() << ")";
    fail(s.str());
  }
  if (q[q.size() - 2] != q.back())
    fail("the trajectory does not end at rest (last two samples differ)");

  // Corner bounds: the largest radius L_s,max = min(L_i, L_{i+1}) / 2 (section 2.3), and the
  // deviation L_s ||dR|| / 4, or the tolerance given to the planner when smaller.
  std::vector<double> corner_bound(static_cast<std::size_t>(std::max(segments, 1)), 0.0);
  std::vector<double> zone(static_cast<std::size_t>(std::max(segments, 1)), 0.0);
  for (int i = 0; i + 1 < segments; ++i) {
    const Eigen::VectorXd d0 = poly[i + 1] - poly[i], d1 = poly[i + 2] - poly[i + 1];
    const double dr = (d1.normalized() - d0.normalized()).norm();
    zone[i] = 0.5 * std::min(d0.norm(), d1.norm());
    corner_bound[i] = std::min(zone[i] * dr / 4, in.corner_tolerance) + in.extra_deviation;
  }
  // Walk the samples through the states segment 0, corner 0, segment 1, corner 1, ... (state 2s is
  // segment s, 2s + 1 the corner after it), never going back. A sample fits segment s when it lies
  // on it, moving forwards along it; it fits corner i when it is within L_s,max (plus the filter's
  // allowance) of the corner point and within the corner's deviation bound of its two segments.
  // A sample may fit several states (a corner's zone covers the ends of its segments; in one axis
  // a reversal retraces them). The fast walk takes the first state each sample fits; when that
  // fails, the full walk keeps every assignment still possible, as hypotheses {state, furthest
  // parameter reached on its segment}, and the trajectory passes while one remains. (The first
  // fit alone failed soak seed 1 019 604: an S-filter turned back from a reversal inside the zone
  // of the corner before it, and the walk, still in that corner, could not skip the segment
  // between.) Of two hypotheses in one state, the lower parameter allows all the other does: one
  // per state is kept.
  const double tol = 1e-9 * scale;
  const int states = 2 * segments - 1;
  const double reach = in.max_velocity.norm() * T * 1.01 + 2 * in.extra_deviation + tol;
  struct Hypothesis {
    int state;
    double last_param;
  };
  // Returns "" when the walk gets through, or what stopped it; the worst excess into `worst`.
  auto walk = [&](bool every_assignment, double& worst) -> std::string {
    std::vector<Hypothesis> live{{0, 0.0}}, next;
    for (std::size_t k = 0; k < q.size(); ++k) {
      next.clear();
      double excess = std::numeric_limits<double>::infinity();  // of the best fit of this sample
      for (const Hypothesis& h : live) {
        const int cur = h.state;
        // Candidates: the current state and the later ones whose skipped segments one period's
        // travel (at most ||V_max|| T) can cover; tiny segments may hold no sample.
        double skipped = 0;
        for (int state = cur; state < states; ++state) {
          const int s = state / 2;
          if (state % 2 == 0 && s >= cur / 2 + 2) skipped += (poly[s] - poly[s - 1]).norm();
          if (skipped > reach) break;
          double param = 0;
          if (state % 2 == 0) {
            const double length = (poly[s + 1] - poly[s]).norm();
            const double d = distance_to_segment(q[k], poly[s], poly[s + 1], &param);
            if (d > tol + in.extra_deviation) continue;
            // Staying on a segment: forwards along it (the path may retrace a segment after a
            // reversal; then the sample belongs to a later one).
            if (state == cur && param * length + tol < h.last_param * length) continue;
            if (state == cur && k > 0 &&
                (q[k] - q[k - 1]).dot(poly[s + 1] - poly[s]) < -tol * length)
              continue;
            if (state == cur) param = std::max(param, h.last_param);
            excess = std::min(excess, d - in.extra_deviation);
          } else {
            if ((q[k] - poly[s + 1]).norm() > zone[s] + in.extra_deviation + tol) continue;
            const double d = std::min(distance_to_segment(q[k], poly[s], poly[s + 1], nullptr),
                                      distance_to_segment(q[k], poly[s + 1], poly[s + 2], nullptr));
            if (d > corner_bound[s] + tol) continue;
            excess = std::min(excess, d - corner_bound[s]);
          }
          auto same = std::find_if(next.begin(), next.end(),
                                   [state](const Hypothesis& n) { return n.state == state; });
          if (same == next.end())
            next.push_back({state, param});
          else
            same->last_param = std::min(same->last_param, param);
          if (!every_assignment) break;
        }
        if (!every_assignment && !next.empty()) break;
      }
      if (next.empty()) {
        const int cur = live.front().state;  // the earliest state the walk could still be in
        std::ostringstream s;
        s << "sample " << k << " is off the path or moves backwards after "
          << (cur % 2 ? "corner " : "segment ") << cur / 2;
        return s.str();
      }
      worst = std::max(worst, excess);
      std::sort(next.begin(), next.end(),
                [](const Hypothesis& a, const Hypothesis& b) { return a.state < b.state; });
      live.swap(next);
    }
    return "";
  };
  double worst = -1e300;
  std::string stopped = walk(false, worst);
  if (!stopped.empty()) {
    worst = -1e300;
    stopped = walk(true, worst);
  }
  r.worst_deviation_excess = worst;
  if (!stopped.empty()) fail(stopped);
  // Reaching the end is the exact-last-sample check above: segments shorter than one period's
  // travel may hold no sample of their own, so the walk need not visit the last state.
  return r;
}

}  // namespace mrtsltp::planner::testing
