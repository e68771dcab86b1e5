#include "mrtsltp/sim/scenario/bundled_model.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>

#include "bundled_model_text.hpp"

namespace mrtsltp::sim {

namespace {

constexpr std::string_view kText(scenario_detail::kBundledModelText,
                                 sizeof scenario_detail::kBundledModelText - 1);

// The integer value of attribute `name` (name="N") in the bundled model's text; 0 if absent.
int attribute(std::string_view name) {
  const std::string key = " " + std::string(name) + "=\"";
  const std::size_t at = kText.find(key);
  if (at == std::string_view::npos) return 0;
  return std::atoi(std::string(kText.substr(at + key.size(), 16)).c_str());
}

}  // namespace

bool is_bundled_model(const std::string& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() != static_cast<std::streamoff>(kText.size())) return false;
  in.seekg(0);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes == kText;
}

OffscreenSize bundled_model_offscreen() { return {attribute("offwidth"), attribute("offheight")}; }

void check_offscreen_buffer(const Scenario& scenario, OffscreenSize buffer) {
  const RenderConfig& render = scenario.render;
  if (!render.enabled || (buffer.width >= render.width && buffer.height >= render.height)) return;
  throw ScenarioError(scenario.model_origin + ": the offscreen buffer " +
                      std::to_string(buffer.width) + "x" + std::to_string(buffer.height) +
                      " is smaller than the frames' " + std::to_string(render.width) + "x" +
                      std::to_string(render.height) +
                      " (render.width, render.height); raise <visual><global offwidth "
                      "offheight/> in the model");
}

}  // namespace mrtsltp::sim
