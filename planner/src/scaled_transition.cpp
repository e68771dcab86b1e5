#include "scaled_transition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrtsltp::planner {

void ScaledTransition::Parabola::derivatives(double tau, Eigen::Index j, double& velocity,
                                             double& acceleration) const {
  acceleration = corner_.accel * corner_.accel_direction[j];  // A_t,j
  velocity = speed_ * in_.direction[j] + acceleration * tau;  // v_t R_ij + A_t,j tau
}

void ScaledTransition::BlendTraversal::derivatives(double tau, Eigen::Index j, double& velocity,
                                                   double& acceleration) const {
  if (tau != state_tau_) {
    state_ = blend_.state_at(knots_, tau);
    state_tau_ = tau;
  }
  velocity = blend_.axis_velocity(state_, j);
  acceleration = blend_.axis_acceleration(state_, j);
}

void ScaledTransition::rate_bounds(const Traversal& traversal,
                                   const Eigen::VectorXd& max_acceleration, double tau,
                                   double sigma, double& lo, double& hi) {
  lo = -std::numeric_limits<double>::infinity();
  hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < traversal.axes(); ++j) {
    double slope, accel;  // p'_j(tau), p''_j(tau)
    traversal.derivatives(tau, j, slope, accel);
    if (slope == 0) continue;
    const double a = (-max_acceleration[j] - accel * sigma * sigma) / slope;
    const double b = (max_acceleration[j] - accel * sigma * sigma) / slope;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  lo = std::min(lo, 0.0);
  hi = std::max(hi, 0.0);
}

ScaledTransition::End ScaledTransition::advance(double local, double target,
                                                const Traversal& traversal,
                                                const Eigen::VectorXd& max_acceleration,
                                                double period) {
  const double span = local - local_;
  if (span <= 0) return End::None;
  const int steps = std::max(1, static_cast<int>(std::ceil(span / (period / 16))));
  const double h = span / steps;
  for (int i = 0; i < steps; ++i) {
    // The rate allowed at the step's start and at its predicted end (the bounds move with tau
    // and sigma), the smaller of the two, and sigma changing by at most 0.05 per step.
    auto rate_at = [&](double tau, double sigma) {
      double lo, hi;
      rate_bounds(traversal, max_acceleration, tau, sigma, lo, hi);
      const double step_limit = 0.05 / h;
      if (sigma_ > target) return std::max({0.9 * lo, (target - sigma_) / h, -step_limit});
      if (sigma_ < target) return std::min({0.9 * hi, (target - sigma_) / h, step_limit});
      return 0.0;
    };
    const double first = rate_at(tau_, sigma_);
    const double second =
        rate_at(tau_ + sigma_ * h + 0.5 * first * h * h, std::clamp(sigma_ + first * h, 0.0, 1.0));
    const double rate = std::abs(second) < std::abs(first) ? second : first;
    double dt = h;
    End end = End::None;
    if (rate < 0 && sigma_ + rate * h <= 0) {  // at rest within this step
      dt = -sigma_ / rate;
      end = End::AtRest;
    }
    const double advance = sigma_ * dt + 0.5 * rate * dt * dt;
    if (tau_ + advance >= traversal.duration()) {  // the transition ends within this step
      const double left = traversal.duration() - tau_;
      // The root of sigma dt + rate dt^2 / 2 = left, in the form that does not cancel.
      dt = 2 * left / (sigma_ + std::sqrt(std::max(0.0, sigma_ * sigma_ + 2 * rate * left)));
      tau_ = traversal.duration();
      sigma_ = std::max(0.0, sigma_ + rate * dt);
      local_ += i * h + dt;
      return End::Transition;
    }
    tau_ += advance;
    sigma_ = std::max(0.0, sigma_ + rate * dt);
    if (end == End::AtRest) {
      sigma_ = 0;
      local_ += i * h + dt;
      return end;
    }
  }
  local_ = local;
  return End::None;
}

}  // namespace mrtsltp::planner
