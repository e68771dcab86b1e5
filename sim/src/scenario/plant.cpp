// The two plant presets. Every figure and its source: docs/robot-model.md, "The plant".
#include "mrtsltp/sim/scenario/plant.hpp"

namespace mrtsltp::sim {

const char* plant_preset_name(PlantPreset preset) {
  switch (preset) {
    case PlantPreset::PaperBench: return "paper-bench";
    case PlantPreset::Loaded: return "loaded";
  }
  return "";
}

PlantParameters plant_preset(PlantPreset preset) {
  PlantParameters p;
  p.preset = preset;
  // AC servo motors of 750 W (axes 1, 2), 400 W (3), 200 W (4), 100 W (5, 6): rotor inertias of
  // the Yaskawa Sigma-7 SGM7J series, rounded; the ratios of RV (1-3) and harmonic (4-6) reducers.
  p.rotor_inertia_kgm2 = {1.0e-4, 1.0e-4, 0.30e-4, 0.14e-4, 0.06e-4, 0.05e-4};
  p.gear_ratio = {121, 153, 121, 81, 80, 50};
  if (preset == PlantPreset::PaperBench) {
    // A bare motor: bearing and seal friction, about 1 % of the rated torque (2.39, 1.27, 0.637,
    // 0.318 N m), times the ratio; no reducer, no viscous loss to speak of. The torque limit is the
    // motor's peak torque (3 x rated) times the ratio.
    p.coulomb_friction_nm = {2.9, 3.7, 1.5, 0.52, 0.25, 0.16};
    p.viscous_friction_nms_rad = {0, 0, 0, 0, 0, 0};
    p.torque_limit_nm = {866, 1096, 462, 155, 76, 48};
    return p;
  }
  p.payload_kg = 5;
  // RV-20E class (axes 1, 2: about 49 N m/arcmin), RV-6E class (3), harmonic CSF-20, -17, -14
  // (K3) for the wrist.
  p.joint_stiffness_nm_rad = {1.7e5, 1.7e5, 6.8e4, 2.5e4, 1.3e4, 5.7e3};
  p.reducer_damping_ratio = {0.05, 0.05, 0.05, 0.05, 0.05, 0.05};
  // Reducer and motor friction referred to the joint: Coulomb of the order identified on 6-kg
  // arms, viscous as the model's joint damping had it (docs/simulation.md).
  p.coulomb_friction_nm = {8, 8, 4, 1.5, 1.5, 1};
  p.viscous_friction_nms_rad = {8, 8, 5, 0.2, 0.2, 0.1};
  // The reducers' momentary peak output torque.
  p.torque_limit_nm = {400, 500, 250, 60, 60, 30};
  return p;
}

}  // namespace mrtsltp::sim
