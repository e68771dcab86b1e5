// The `plant:` section: a preset and per-key overrides, one number for every axis or a list of six
// (docs/scenarios.md).
#include <string>

#include "sections.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// Above these a value is a unit mistake rather than an arm of this size: 100 kg at the tool of a
// 0.9 m arm, a reducer of ratio 1000 (the encoder's 32-bit position would span only +-13 rad).
constexpr double kMaxPayload = 100;
constexpr double kMaxGearRatio = 1000;

enum class Range { Positive, NonNegative };

void read_per_axis(const Value& value, Range range, double max, PlantParameters::PerAxis& out) {
  const std::vector<Value> elements =
      value.is_list() ? value.list(kAxes) : std::vector<Value>(kAxes, value);
  for (std::size_t j = 0; j < elements.size(); ++j) {
    const Value& e = elements[j];
    const double x = range == Range::Positive ? e.positive() : e.non_negative();
    if (x > max) e.fail("must be at most " + number_text(max) + ", got " + e.text());
    out[j] = x;
  }
}

}  // namespace

PlantParameters read_plant(const std::optional<Value>& section) {
  if (!section) return plant_preset(PlantPreset::Loaded);
  const Map map =
      section->map({"preset", "payload_kg", "joint_stiffness_nm_rad", "coulomb_friction_nm",
                    "viscous_friction_nms_rad", "rotor_inertia_kgm2", "gear_ratio"});
  PlantPreset preset = PlantPreset::Loaded;
  if (auto v = map.get("preset")) {
    const std::string name = v->choice(
        {plant_preset_name(PlantPreset::PaperBench), plant_preset_name(PlantPreset::Loaded)});
    if (name == plant_preset_name(PlantPreset::PaperBench)) preset = PlantPreset::PaperBench;
  }
  PlantParameters plant = plant_preset(preset);
  // The bench has nothing behind the motors: a payload or a reducer there would be ignored.
  for (const char* key : {"payload_kg", "joint_stiffness_nm_rad"}) {
    if (auto v = map.get(key); v && !plant.loaded())
      v->fail("the paper-bench preset has no load (motors without load); use preset: loaded");
  }
  if (auto v = map.get("payload_kg")) {
    plant.payload_kg = v->non_negative();
    if (plant.payload_kg > kMaxPayload)
      v->fail("must be at most " + number_text(kMaxPayload) + " kg, got " + v->text());
  }
  constexpr double kUnbounded = 1e12;
  if (auto v = map.get("joint_stiffness_nm_rad"))
    read_per_axis(*v, Range::Positive, kUnbounded, plant.joint_stiffness_nm_rad);
  if (auto v = map.get("coulomb_friction_nm"))
    read_per_axis(*v, Range::NonNegative, kUnbounded, plant.coulomb_friction_nm);
  if (auto v = map.get("viscous_friction_nms_rad"))
    read_per_axis(*v, Range::NonNegative, kUnbounded, plant.viscous_friction_nms_rad);
  if (auto v = map.get("rotor_inertia_kgm2"))
    read_per_axis(*v, Range::Positive, kUnbounded, plant.rotor_inertia_kgm2);
  if (auto v = map.get("gear_ratio")) {
    read_per_axis(*v, Range::Positive, kMaxGearRatio, plant.gear_ratio);
    // A ratio below 1 would be a speed-up gear; the encoder is on the motor.
    const std::vector<Value> elements =
        v->is_list() ? v->list(kAxes) : std::vector<Value>(kAxes, *v);
    for (std::size_t j = 0; j < elements.size(); ++j) {
      if (plant.gear_ratio[j] < 1)
        elements[j].fail("must be at least 1, got " + elements[j].text());
    }
  }
  return plant;
}

}  // namespace mrtsltp::sim::scenario_detail
