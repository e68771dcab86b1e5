#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

const char* fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::FollowingError: return "following_error";
    case FaultKind::Watchdog: return "watchdog";
    case FaultKind::Communication: return "communication";
    case FaultKind::DriveFault: return "drive_fault";
    case FaultKind::Underrun: return "underrun";
    case FaultKind::PhysicsDiverged: return "physics_diverged";
  }
  return "";
}

}  // namespace mrtsltp::sim
