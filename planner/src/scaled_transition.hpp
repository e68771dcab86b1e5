// Braking (or speeding up again) inside a transition that is under way, when a command arrives
// there (beyond the paper, whose eq. 24-29 revise only a transition not yet begun). The
// transition's geometry is kept and its planned traversal p(tau) is followed with a time scale,
// tau' = sigma (0 <= sigma <= 1, 1 = as planned). Each axis then moves with p'(tau) sigma and
// accelerates with p''(tau) sigma^2 + p'(tau) sigma'; the planned |p''_j| <= A_max^j leaves room
// for a sigma' of either sign when sigma <= 1, found per axis. For the paper's parabola
// p'(tau) = v_t R_i + A_t tau and p'' = A_t; for the geometric blend they are those of its pieces
// (geometric_blend.hpp). sigma goes towards a target (the corner's cap over the transition's
// speed, 0 for a stop) at 90 % of the most the limits allow, in steps of 1/16 of a period (the
// margin covers the change within a step).
#pragma once

#include <Eigen/Core>

#include "geometric_blend.hpp"
#include "segment.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

class ScaledTransition {
 public:
  // The planned traversal of the transition under way: its duration, and at its time tau each
  // axis's velocity p'_j(tau) and acceleration p''_j(tau).
  class Traversal {
   public:
    virtual double duration() const = 0;
    virtual void derivatives(double tau, Eigen::Index j, double& velocity,
                             double& acceleration) const = 0;
    virtual Eigen::Index axes() const = 0;

   protected:
    ~Traversal() = default;
  };
  // The paper's parabola at the end of segment `in`, planned at speed v_t and lasting t_m.
  class Parabola final : public Traversal {
   public:
    Parabola(const Segment& in, const Corner& corner, double speed, double duration)
        : in_(in), corner_(corner), speed_(speed), duration_(duration) {}
    double duration() const override { return duration_; }
    void derivatives(double tau, Eigen::Index j, double& velocity,
                     double& acceleration) const override;
    Eigen::Index axes() const override { return in_.direction.size(); }

   private:
    const Segment& in_;
    const Corner& corner_;
    double speed_, duration_;
  };
  // The geometric blend with its knots.
  class BlendTraversal final : public Traversal {
   public:
    BlendTraversal(const GeometricBlend& blend, const BlendKnots& knots, Eigen::Index axes)
        : blend_(blend), knots_(knots), axes_(axes), duration_(blend.duration(knots)) {}
    double duration() const override { return duration_; }
    void derivatives(double tau, Eigen::Index j, double& velocity,
                     double& acceleration) const override;
    Eigen::Index axes() const override { return axes_; }

   private:
    const GeometricBlend& blend_;
    const BlendKnots& knots_;
    Eigen::Index axes_;
    double duration_;
    mutable double state_tau_ = -1;  // the state of the last tau asked for, for the other axes
    mutable GeometricBlend::State state_{};
  };
  enum class End {
    None,        // still under way at the local time asked for
    Transition,  // the transition ended: at local(), with its exit speed times sigma()
    AtRest,      // sigma reached 0 at tau() on the transition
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
  End advance(double local, double target, const Traversal& traversal,
              const Eigen::VectorXd& max_acceleration, double period);

  double tau() const { return tau_; }      // the planned traversal's time reached
  double sigma() const { return sigma_; }  // the time scale
  double local() const { return local_; }  // the block's local time at which tau and sigma hold

 private:
  // The range [lo, hi] of sigma' that keeps every axis within its limit at (tau, sigma); it always
  // contains 0.
  static void rate_bounds(const Traversal& traversal, const Eigen::VectorXd& max_acceleration,
                          double tau, double sigma, double& lo, double& hi);

  double tau_ = 0;
  double sigma_ = 1;
  double local_ = 0;
};

}  // namespace mrtsltp::planner
