#include "mujoco_error_trap.hpp"

#include <mujoco/mujoco.h>

#include <string>

namespace mrtsltp::report::detail {

namespace {
// Unwinding through MuJoCo's C frames relies on their unwind tables (present on x86-64 Linux
// builds); the frames own no resources that the callers do not release themselves.
[[noreturn]] void throw_mujoco_error(const char* msg) {
  throw MujocoError(std::string("MuJoCo: ") + msg);
}
}  // namespace

MujocoErrorTrap::MujocoErrorTrap() : previous_(mju_user_error) {
  mju_user_error = throw_mujoco_error;
}

MujocoErrorTrap::~MujocoErrorTrap() { mju_user_error = previous_; }

}  // namespace mrtsltp::report::detail
