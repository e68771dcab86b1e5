// The mechanics a scenario simulates (docs/robot-model.md, "The plant"): per axis a motor rotor
// (inertia, gear ratio) and, on the loaded arm, the reducer between it and the link as a torsional
// spring-damper; friction on the rotor; a payload at the tool. Two named presets, each value
// overridable by the scenario's `plant:` section. No MuJoCo here: sim/plant applies these to the
// model.
#pragma once

#include <array>

namespace mrtsltp::sim {

enum class PlantPreset {
  // The paper's experiment (section 5.2): the six servo motors without load. Only the rotors are
  // simulated; the arm drawn and the tool point are the forward kinematics of the motor angles.
  PaperBench,
  // The arm: rotors, reducers (spring-damper), links with gravity, the payload. The default.
  Loaded,
};
// "paper-bench", "loaded": the one spelling in scenario files and summary.json.
const char* plant_preset_name(PlantPreset preset);

struct PlantParameters {
  using PerAxis = std::array<double, 6>;
  PlantPreset preset = PlantPreset::Loaded;
  double payload_kg = 0;               // at the tool centre (loaded only)
  PerAxis joint_stiffness_nm_rad{};    // reducer torsional stiffness, joint side (loaded only)
  PerAxis reducer_damping_ratio{};     // of the reducer's spring against the link (loaded only)
  PerAxis coulomb_friction_nm{};       // on the rotor, referred to the joint
  PerAxis viscous_friction_nms_rad{};  // on the rotor, referred to the joint
  PerAxis rotor_inertia_kgm2{};        // motor side; the joint sees it times gear_ratio^2
  PerAxis gear_ratio{};                // motor turns per joint turn (the drive's too)
  PerAxis torque_limit_nm{};           // the drives' max torque 0x6072, joint side

  bool loaded() const { return preset == PlantPreset::Loaded; }
};

// The preset's values (their sources: docs/robot-model.md).
PlantParameters plant_preset(PlantPreset preset);

}  // namespace mrtsltp::sim
