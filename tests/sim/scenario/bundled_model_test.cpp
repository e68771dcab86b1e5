// The bundled model known without MuJoCo (sim/scenario/bundled_model.hpp): recognised by its bytes
// wherever it lies, and nothing else is; the offscreen-buffer check of the frames. That its bytes
// are what MuJoCo loads, with the same buffer, is tested with MuJoCo in sim_tests.
#include "mrtsltp/sim/scenario/bundled_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

namespace fs = std::filesystem;

const std::string kModel = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class BundledModel : public ScenarioDirectory {};

TEST_F(BundledModel, IsRecognisedByItsBytesWhereverItLies) {
  EXPECT_TRUE(is_bundled_model(kModel));
  EXPECT_TRUE(is_bundled_model(root() + "/models/robot6.xml"));  // a copy
  const std::string bytes = read_bytes(kModel);
  ASSERT_GT(bytes.size(), 1000u);
  // The same size with one byte changed, anywhere; one byte more or less; other files.
  for (const std::size_t at : {std::size_t{0}, bytes.size() / 2, bytes.size() - 1}) {
    std::string changed = bytes;
    changed[at] = changed[at] == ' ' ? '\t' : ' ';
    std::ofstream(root() + "/changed.xml", std::ios::binary) << changed;
    EXPECT_FALSE(is_bundled_model(root() + "/changed.xml")) << "byte " << at;
  }
  std::ofstream(root() + "/longer.xml", std::ios::binary) << bytes << "\n";
  EXPECT_FALSE(is_bundled_model(root() + "/longer.xml"));
  std::ofstream(root() + "/shorter.xml", std::ios::binary) << bytes.substr(0, bytes.size() - 1);
  EXPECT_FALSE(is_bundled_model(root() + "/shorter.xml"));
  EXPECT_FALSE(is_bundled_model(root() + "/missing.xml"));
  EXPECT_FALSE(is_bundled_model(root() + "/models"));  // a folder
  EXPECT_FALSE(is_bundled_model(""));
}

TEST_F(BundledModel, FramesMustFitTheOffscreenBuffer) {
  Scenario s;
  s.model_origin = "s.yaml:3:8: model";
  s.render.width = 1280;
  s.render.height = 720;
  EXPECT_NO_THROW(check_offscreen_buffer(s, {1280, 720}));
  for (const OffscreenSize small : {OffscreenSize{1279, 720}, OffscreenSize{1280, 719}}) {
    try {
      check_offscreen_buffer(s, small);
      ADD_FAILURE() << "accepted " << small.width << "x" << small.height;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()),
                "s.yaml:3:8: model: the offscreen buffer " + std::to_string(small.width) + "x" +
                    std::to_string(small.height) +
                    " is smaller than the frames' 1280x720 (render.width, render.height); raise "
                    "<visual><global offwidth offheight/> in the model");
    }
  }
  s.render.enabled = false;  // no frames: any buffer
  EXPECT_NO_THROW(check_offscreen_buffer(s, {16, 16}));
}

}  // namespace
}  // namespace mrtsltp::sim
