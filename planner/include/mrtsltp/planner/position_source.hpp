// Buffer 1 -> buffer 2 of the paper's Fig. 28, written once for every caller: before each sample,
// keep the planner's window full from a source of positions. A source may hold the whole path
// (WaypointSource), read it as it goes (a file or a pipe), or have nothing ready for a while (a
// producer slower than the robot: the planner then plans with what it knows and may wait,
// PlannerStatus::Starved).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/waypoints.hpp"

namespace mrtsltp::planner {

class PositionSource {
 public:
  virtual ~PositionSource() = default;
  // True when no more positions will come: the last one handed out ends the path. (A reader may
  // read ahead to know.)
  virtual bool exhausted() = 0;
  // The next position, valid until the next call, and the feed V_F of the segment that ends at it
  // (infinity: none, the axes' limits alone bind); nullptr when none is ready yet.
  virtual const Eigen::VectorXd* next(double& feed) = 0;
};

// Appends positions from `source` while the planner can take one (can_append()) and the source
// has one, and calls finish() as soon as the source is exhausted. Call it before each
// next_sample(). What append() throws passes through; the source knows which position it was.
void fill_window(RealtimePlanner& planner, PositionSource& source);

// The positions of a Waypoints after the first (the planner starts at the first), with their
// feeds. Keeps a reference to the waypoints.
class WaypointSource final : public PositionSource {
 public:
  explicit WaypointSource(const Waypoints& waypoints) : waypoints_(waypoints) {}
  bool exhausted() override { return next_ >= waypoints_.positions.size(); }
  const Eigen::VectorXd* next(double& feed) override;
  // The index of the position handed out last (0: none yet).
  std::size_t last_index() const { return next_ - 1; }

 private:
  const Waypoints& waypoints_;
  std::size_t next_ = 1;
};

}  // namespace mrtsltp::planner
