// What the light `check` assumes of the bundled model (sim/scenario/bundled_model.hpp), checked
// with MuJoCo: the bytes it recognises are the model's, which loads with every plant preset as a
// run loads it, and the offscreen buffer it reads from the text is MuJoCo's.
#include <gtest/gtest.h>

#include <string>

#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/plant/robot.hpp"
#include "mrtsltp/sim/scenario/bundled_model.hpp"

namespace mrtsltp::sim {
namespace {

const std::string kModel = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";

TEST(BundledModelMujoco, TheLightCheckAgreesWithMujoco) {
  ASSERT_TRUE(is_bundled_model(kModel));
  for (const PlantPreset preset : {PlantPreset::Loaded, PlantPreset::PaperBench}) {
    const Robot robot(kModel, plant_preset(preset), 1);
    const OffscreenSize light = bundled_model_offscreen();
    EXPECT_EQ(light.width, robot.model()->vis.global.offwidth);
    EXPECT_EQ(light.height, robot.model()->vis.global.offheight);
    Scenario scenario;
    scenario.model_file = kModel;
    scenario.plant = plant_preset(preset);
    scenario.render.width = light.width;
    scenario.render.height = light.height;
    EXPECT_NO_THROW(check_model(scenario));
    scenario.render.width = light.width + 1;  // one pixel more than both say the buffer holds
    EXPECT_THROW(check_model(scenario), ScenarioError);
  }
}

}  // namespace
}  // namespace mrtsltp::sim
