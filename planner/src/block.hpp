// The block being executed (Algorithm 2): the straight part of the front segment, from where the
// previous transition left it, and the transition at its end; with where the robot holds when it
// is not moving. Its state is one of BlockState.
#pragma once

#include <Eigen/Core>

#include "block_clock.hpp"
#include "geometric_blend.hpp"
#include "scaled_transition.hpp"
#include "segment_window.hpp"
#include "straight_profile.hpp"

namespace mrtsltp::planner {

enum class BlockState {
  Idle,              // at rest without a block: before the first motion, or waiting for positions
  Straight,          // on the straight part, which ends where the transition begins
  StraightToRest,    // on the straight part, braking to rest before the segment's end (a stop,
                     // or the end of a geometric blend's window: SegmentWindow::rest_leg)
  Transition,        // on the transition at the front segment's end, as planned
  ScaledTransition,  // on that transition with a time scale: braking, or speeding up again
  Stopped,           // at rest on the front segment after a stop (at `hold`)
  StoppedInTransition,  // at rest on the transition's parabola after a stop; resume goes on along
                        // it
  Done,                 // at the last position of a finished stream
};

struct Block {
  Block(double period, const Eigen::Ref<const Eigen::VectorXd>& start)
      : clock(period), hold(start) {}

  bool on_straight() const {
    return state == BlockState::Straight || state == BlockState::StraightToRest;
  }
  bool moving() const {
    return on_straight() || state == BlockState::Transition ||
           state == BlockState::ScaledTransition;
  }
  bool stopped() const {
    return state == BlockState::Stopped || state == BlockState::StoppedInTransition;
  }

  bool geometric() const { return end_leg > 0; }
  // A geometric blend whose knots, planned under a stop, come to rest inside the curve.
  bool rests_inside_blend() const { return geometric() && knots.last() < kBlendPieces; }
  // The position at the block's local time (on the straight part, or on the transition that ends
  // the front segment at `corner_point`) into `out`, and the generalized path speed there.
  double position(const SegmentWindow::Slot& front, const Eigen::VectorXd& corner_point,
                  const AxisLimits& limits, double local, Eigen::Ref<Eigen::VectorXd> out) const;
  // The transition's fastest speed as planned (the paper's: v_t throughout), and its speed when
  // it ends.
  double transition_peak_speed() const;
  double exit_speed() const;

  BlockState state = BlockState::Idle;
  BlockClock clock;
  double start_offset = 0;  // distance along the front segment where the straight part starts
  StraightProfile straight;
  bool rest_for_stop = false;  // a StraightToRest block brakes for a stop (not the window's end)
  double corner_speed = 0;     // the speed where the transition begins (the paper's v_t)
  double transition_time = 0;  // its duration, t_m for the paper's (0: none)
  // A geometric blend (geometric_blend.hpp): its leg (0: the paper's transition, or none) and
  // knots.
  double end_leg = 0;
  BlendKnots knots;
  double stop_u = 0;        // where a stop left the geometric blend at rest (StoppedInTransition)
  ScaledTransition scaled;  // its time scale, in ScaledTransition and StoppedInTransition
  Eigen::VectorXd hold;     // the position while stopped
};

}  // namespace mrtsltp::planner
