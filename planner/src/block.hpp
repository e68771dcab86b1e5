// The block being executed (Algorithm 2): the straight part of the front segment, from where the
// previous transition left it, and the transition at its end; with where the robot holds when it
// is not moving. Its state is one of BlockState.
#pragma once

#include <Eigen/Core>

#include "block_clock.hpp"
#include "scaled_transition.hpp"
#include "segment_window.hpp"
#include "straight_profile.hpp"

namespace mrtsltp::planner {

enum class BlockState {
  Idle,              // at rest without a block: before the first motion, or waiting for positions
  Straight,          // on the straight part, which ends where the transition begins
  StraightToRest,    // on the straight part, braking to rest before the segment's end (a stop)
  Transition,        // on the transition at the front segment's end, as planned (speed v_t)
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

  // The position at the block's local time (on the straight part, or on the transition that ends
  // the front segment at `corner_point`) into `out`, and the generalized path speed there.
  double position(const SegmentWindow::Slot& front, const Eigen::VectorXd& corner_point,
                  double local, Eigen::Ref<Eigen::VectorXd> out) const;

  BlockState state = BlockState::Idle;
  BlockClock clock;
  double start_offset = 0;  // distance along the front segment where the straight part starts
  StraightProfile straight;
  double corner_speed = 0;     // v_t at the front segment's end corner
  double transition_time = 0;  // t_m of that transition (0: none)
  ScaledTransition scaled;     // its time scale, in ScaledTransition and StoppedInTransition
  Eigen::VectorXd hold;        // the position while stopped
};

}  // namespace mrtsltp::planner
