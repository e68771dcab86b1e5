// Braking (or speeding up again) inside a transition that is under way, when a command arrives
// there (beyond the paper, whose eq. 24-29 revise only a transition not yet begun). The parabola's
// geometry is kept and traversed with a time scale, tau' = sigma (0 <= sigma <= 1, 1 = as
// planned). Each axis then moves with p'(tau) sigma and accelerates with
// A_t sigma^2 + p'(tau) sigma', where p'(tau) = v_t R_i + A_t tau; |A_t,j| sigma^2 <= A_max^j
// leaves room for a sigma' of either sign, found per axis. sigma goes towards a target (the
// corner's cap over v_t, 0 for a stop) at 90 % of the most the limits allow, in steps of 1/16 of
// a period (the margin covers the change within a step).
#pragma once

#include <Eigen/Core>

#include "segment.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

class ScaledTransition {
 public:
  // The transition being traversed: the one at the end of segment `in`, planned at speed v_t and
  // lasting t_m as planned.
  struct Parabola {
    const Segment& in;
    const Corner& corner;
    double speed;     // v_t
    double duration;  // t_m
  };
  enum class End {
    None,        // still under way at the local time asked for
    Transition,  // the parabola ended: at local(), with the speed v_t sigma()
    AtRest,      // sigma reached 0 at tau() on the parabola
  };

  // Takes over from the planned traversal at the block's local time `local`, where it has reached
  // `tau` (sigma = 1).
  void begin(double local, double tau) {
    tau_ = tau;
    sigma_ = 1;
    local_ = local;
  }
  // Goes on from rest at the block's local time `local` (a resume after it came to rest).
  void resume_at(double local) { local_ = local; }
  // Advances to the block's local time `local` with sigma heading for `target`, within the axes'
  // max_acceleration, in steps of period / 16.
  End advance(double local, double target, const Parabola& parabola,
              const Eigen::VectorXd& max_acceleration, double period);

  double tau() const { return tau_; }      // the parabola's nominal time reached
  double sigma() const { return sigma_; }  // the time scale
  double local() const { return local_; }  // the block's local time at which tau and sigma hold

 private:
  // The range [lo, hi] of sigma' that keeps every axis within its limit at (tau, sigma); it always
  // contains 0.
  static void rate_bounds(const Parabola& parabola, const Eigen::VectorXd& max_acceleration,
                          double tau, double sigma, double& lo, double& hi);

  double tau_ = 0;
  double sigma_ = 1;
  double local_ = 0;
};

}  // namespace mrtsltp::planner
