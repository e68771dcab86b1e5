#include "mrtsltp/report/render/frame_render.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "mrtsltp/report/render/contact_sheet.hpp"
#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using test::count_pixels;
using test::Region;
using test::whole;
using ::testing::HasSubstr;

// A three-link arm with a green middle link, a checker floor and a gradient sky: small, but lit,
// shadowed and textured like a real scene.
constexpr const char* kArmXml = R"(<mujoco model="test_arm">
  <visual><global offwidth="1280" offheight="720"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.95 0.96 0.98" rgb2="0.7 0.75 0.8"
             width="64" height="64"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.8 0.8 0.8" rgb2="0.7 0.7 0.7"
             width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light pos="0.5 -0.5 2.5" dir="-0.2 0.2 -1" directional="true" castshadow="true"/>
    <geom type="plane" size="1.5 1.5 0.1" material="floor"/>
    <body pos="0 0 0.1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.06" rgba="0.85 0.55 0.2 1"/>
      <body pos="0 0 0.4">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.45 0 0" size="0.05" rgba="0.15 0.7 0.15 1"/>
        <body pos="0.45 0 0">
          <joint name="j3" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0.35 0 0" size="0.04" rgba="0.85 0.55 0.2 1"/>
          <site name="tcp" pos="0.35 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

mjModel* load_xml(const std::string& xml) {
  test::ScratchDir dir;
  const std::string path = dir.file("model.xml");
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(xml.c_str(), f);
  std::fclose(f);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) {
    throw std::runtime_error(std::string("test model: ") + error);
  }
  return m;
}

bool magenta(int r, int g, int b) { return r > 140 && b > 140 && g + 70 < r && g + 70 < b; }
bool green(int r, int g, int b) { return g > r + 50 && g > b + 50; }

class FrameRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = load_xml(kArmXml);
    data_ = mj_makeData(model_);
    ctx_ = new OffscreenContext(model_);
  }
  static void TearDownTestSuite() {
    delete ctx_;
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  void SetUp() override { pose(0.3, 0.4, 0.8); }

  static void pose(double q1, double q2, double q3) {
    data_->qpos[0] = q1;
    data_->qpos[1] = q2;
    data_->qpos[2] = q3;
    mj_forward(model_, data_);
  }

  // The tool-centre point as q1 sweeps, i.e. an arc the arm really reaches.
  static Polyline tool_arc(const std::string& name, Color c, int n) {
    Polyline p{name, c, {}, 0.01};
    const int tcp = mj_name2id(model_, mjOBJ_SITE, "tcp");
    for (int i = 0; i < n; ++i) {
      pose(-1.0 + 2.0 * i / (n - 1), 0.4, 0.8);
      const mjtNum* x = data_->site_xpos + 3 * tcp;
      p.points.push_back({x[0], x[1], x[2]});
    }
    pose(0.3, 0.4, 0.8);
    return p;
  }

  static FrameSpec view() {
    FrameSpec spec;
    spec.camera.lookat = std::array<double, 3>{0.2, 0.0, 0.4};
    spec.camera.distance = 2.0;
    return spec;
  }

  static mjModel* model_;
  static mjData* data_;
  static OffscreenContext* ctx_;
};
mjModel* FrameRender::model_ = nullptr;
mjData* FrameRender::data_ = nullptr;
OffscreenContext* FrameRender::ctx_ = nullptr;

TEST_F(FrameRender, FrameShowsTheSceneAndTheRobot) {
  const Image img = render_frame(*ctx_, model_, data_, view(), 640, 480);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  // Not uniform: the luminance varies widely (sky, floor squares, shading).
  double sum = 0;
  double sum2 = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    const double l = 0.3 * img.rgb[i] + 0.59 * img.rgb[i + 1] + 0.11 * img.rgb[i + 2];
    sum += l;
    sum2 += l * l;
  }
  const double n = img.width * img.height;
  EXPECT_GT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 10.0);
  EXPECT_GT(count_pixels(img, whole(img), green), 300) << "the green link is not visible";
}

TEST_F(FrameRender, PathsAreDrawnInTheirColour) {
  FrameSpec spec = view();
  const Image without = render_frame(*ctx_, model_, data_, spec, 640, 480);
  spec.paths = {tool_arc("preset", Color{0.9F, 0.1F, 0.9F}, 500)};
  const Image with = render_frame(*ctx_, model_, data_, spec, 640, 480);
  EXPECT_EQ(count_pixels(without, whole(without), magenta), 0);
  // The legend (with its swatch) is in the bottom-left corner; the arc must show right of it.
  const Region scene{with.width * 2 / 5, 0, with.width, with.height};
  EXPECT_GT(count_pixels(with, scene, magenta), 300) << "the path is not visible";
}

TEST_F(FrameRender, AVeryLongPathIsThinnedNotCutShort) {
  FrameSpec spec = view();
  spec.legend = false;
  spec.paths = {tool_arc("dense", Color{0.9F, 0.1F, 0.9F}, 100'000)};
  const Image img = render_frame(*ctx_, model_, data_, spec, 640, 480);
  // Both halves of the arc (q1 < 0 and q1 > 0) are drawn.
  FrameSpec first_half = spec;
  first_half.paths[0].points.resize(50'000);
  const Image half = render_frame(*ctx_, model_, data_, first_half, 640, 480);
  const int full_px = count_pixels(img, whole(img), magenta);
  const int half_px = count_pixels(half, whole(half), magenta);
  EXPECT_GT(half_px, 150);
  EXPECT_GT(full_px, half_px + 150) << "the end of the path is missing";
}

TEST_F(FrameRender, CameraSettingsChangeTheView) {
  FrameSpec a = view();
  FrameSpec b = view();
  b.camera.azimuth = a.camera.azimuth + 90.0;
  const Image ia = render_frame(*ctx_, model_, data_, a, 320, 240);
  const Image ib = render_frame(*ctx_, model_, data_, b, 320, 240);
  int differing = 0;
  for (std::size_t i = 0; i < ia.rgb.size(); ++i) {
    differing += std::abs(ia.rgb[i] - ib.rgb[i]) > 30 ? 1 : 0;
  }
  EXPECT_GT(differing, static_cast<int>(ia.rgb.size() / 20));
}

TEST_F(FrameRender, RenderingDoesNotChangeTheState) {
  const std::vector<mjtNum> before(data_->qpos, data_->qpos + model_->nq);
  render_frame(*ctx_, model_, data_, view(), 320, 240);
  EXPECT_EQ(std::vector<mjtNum>(data_->qpos, data_->qpos + model_->nq), before);
}

TEST_F(FrameRender, LabelIsDrawnTopLeft) {
  FrameSpec spec = view();
  const Image plain = render_frame(*ctx_, model_, data_, spec, 640, 480);
  spec.label = "t = 1.25 s";
  const Image labelled = render_frame(*ctx_, model_, data_, spec, 640, 480);
  const Region corner{0, 0, 200, 60};
  auto white_text = [](int r, int g, int b) { return r > 230 && g > 230 && b > 230; };
  EXPECT_GT(count_pixels(labelled, corner, white_text),
            count_pixels(plain, corner, white_text) + 50);
}

TEST_F(FrameRender, ContactSheetTilesLabelledFrames) {
  std::vector<Image> tiles;
  for (int k = 0; k < 4; ++k) {
    pose(-0.9 + 0.6 * k, 0.4, 0.8);
    FrameSpec spec = view();
    spec.label = "t = " + std::to_string(k) + " s";
    tiles.push_back(render_frame(*ctx_, model_, data_, spec, 640, 360));
  }
  const Image sheet = contact_sheet(tiles, 2, 2, 8);
  ASSERT_EQ(sheet.width, 8 + 2 * (320 + 8));
  ASSERT_EQ(sheet.height, 8 + 2 * (180 + 8));
  for (int k = 0; k < 4; ++k) {
    const int x0 = 8 + (k % 2) * (320 + 8);
    const int y0 = 8 + (k / 2) * (180 + 8);
    const Region tile{x0, y0, x0 + 320, y0 + 180};
    EXPECT_GT(count_pixels(sheet, tile, green), 20) << "tile " << k << " shows no robot";
    // Its label: the overlay's dark box in the tile's top-left corner.
    const Region label{x0, y0, x0 + 60, y0 + 20};
    EXPECT_GT(count_pixels(sheet, label, [](int r, int g, int b) { return r + g + b < 360; }), 100)
        << "tile " << k << " has no label";
  }
  // Tiles differ: the robot moved.
  EXPECT_NE(tiles[0].rgb, tiles[3].rgb);

  test::ScratchDir dir;
  write_contact_sheet(tiles, 4, dir.file("sheet.png"));
  const Image back = test::read_png(dir.file("sheet.png"));
  EXPECT_EQ(back.width, 8 + 4 * (640 + 8));
  EXPECT_EQ(back.height, 8 + 360 + 8);
}

TEST_F(FrameRender, ContactSheetRejectsMixedSizes) {
  EXPECT_THROW(contact_sheet({Image(10, 10), Image(10, 11)}, 2), std::invalid_argument);
  EXPECT_THROW(contact_sheet({}, 2), std::invalid_argument);
  EXPECT_THROW(contact_sheet({Image(10, 10)}, 0), std::invalid_argument);
}

TEST_F(FrameRender, BadInputIsRejectedWithAClearMessage) {
  auto expect_invalid = [&](const FrameSpec& spec, const std::string& fragment, int w = 320,
                            int h = 240) {
    try {
      render_frame(*ctx_, model_, data_, spec, w, h);
      ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  };
  FrameSpec one_point = view();
  one_point.paths = {{"actual", colors::orange, {{0, 0, 0}}, 0.01}};
  expect_invalid(one_point, "path 'actual' has 1 points, needs at least 2");

  FrameSpec nan = view();
  nan.paths = {{"preset", colors::blue, {{0, 0, 0}, {0, std::nan(""), 0}}, 0.01}};
  expect_invalid(nan, "path 'preset' has a non-finite point at index 1");

  expect_invalid(view(), "exceeds the offscreen buffer", 1920, 1080);

  mjModel* other = load_xml(kArmXml);
  try {
    render_frame(*ctx_, other, data_, view(), 320, 240);
    ADD_FAILURE() << "a model the context was not made for was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("not the one the rendering context was made for"));
  }
  mj_deleteModel(other);
}

// The project's robot model renders too (when it is there: the report does not depend on it).
TEST(FrameRenderProjectModel, RobotModelRendersWithContent) {
  const std::string path = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << path << " not found";
  }
  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(path.c_str(), nullptr, error, 1000),
                                                 mj_deleteModel);
  ASSERT_TRUE(m) << error;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  mj_forward(m.get(), d.get());
  OffscreenContext ctx(m.get());
  const Image img = render_frame(ctx, m.get(), d.get(), FrameSpec{}, 640, 360);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    colours.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  }
  EXPECT_GT(colours.size(), 200U) << "the frame is (nearly) uniform";
}

}  // namespace
}  // namespace mrtsltp::report
