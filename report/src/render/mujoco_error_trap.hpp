// MuJoCo reports fatal errors through mju_error, which by default prints and exits the process.
// While a trap is alive, they become C++ exceptions instead, so a failed render can be reported.
#pragma once

#include <stdexcept>

namespace mrtsltp::report::detail {

struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MujocoErrorTrap {
 public:
  MujocoErrorTrap();
  ~MujocoErrorTrap();
  MujocoErrorTrap(const MujocoErrorTrap&) = delete;
  MujocoErrorTrap& operator=(const MujocoErrorTrap&) = delete;

 private:
  void (*previous_)(const char*);
};

}  // namespace mrtsltp::report::detail
