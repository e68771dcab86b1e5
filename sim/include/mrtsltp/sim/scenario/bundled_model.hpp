// The robot model bundled with the tool (models/robot6.xml), known without MuJoCo: its bytes are
// compiled in, so the light `mrtsltp check` can tell that a scenario's model is that file, which
// the tests load with MuJoCo as a run does, and check the rest of what `run` needs of it (the
// offscreen buffer for the frames) from its text. Any other model is checked by loading it
// (sim::check_model, in mrtsltp-sim).
#pragma once

#include <string>

#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

// True when `file` holds exactly the bundled model's bytes (false when it cannot be read).
bool is_bundled_model(const std::string& file);

// The size of a model's offscreen buffer, <visual><global offwidth offheight/>.
struct OffscreenSize {
  int width = 0, height = 0;
};

// The bundled model's, read from its text.
OffscreenSize bundled_model_offscreen();

// Throws ScenarioError at the scenario's `model` key when its frames are rendered and do not fit
// into the model's offscreen buffer.
void check_offscreen_buffer(const Scenario& scenario, OffscreenSize buffer);

}  // namespace mrtsltp::sim
