// The colour map's lighting correction: factors recovered from the field's colour on rendered
// frames, robots found under a dimmed and tinted light only with it, nothing changed under the
// light the table was learned for, and no estimate (but a valid output) without a field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "Framework/Math/CameraGeometry.h"
#include "Framework/Parameters.h"
#include "Modules/Perception/Color/IlluminationCorrection.h"
#include "Modules/Perception/ColorMap/ColorMap.h"
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion {
namespace {

const std::string kConfig = std::string(CUEFUSION_SOURCE_DIR) + "/Config";

/// The crossing scenario's light after 30 s.
sim2d::Lighting dimmedTinted() {
  sim2d::Lighting light;
  light.gain = 0.8;
  light.color_cast = {1.05, 1.0, 0.95};
  light.noise_sigma = 4.0;
  return light;
}

/// Robot 0 looking at a blue robot `distance_m` ahead, as the navigation's head pitch sees it.
struct Scene {
  explicit Scene(double distance_m, const sim2d::Lighting& light) {
    scene.lighting = light;
    sim2d::RenderRobot self;
    self.id = 0;
    scene.robots.push_back(self);
    sim2d::RenderRobot other;
    other.id = 1;
    other.team = sim2d::TeamColor::blue;
    other.pose = {{distance_m, 0.1}, 3.0};
    scene.robots.push_back(other);
    view.robot_id = 0;
    view.head_pitch_rad = 0.35;
    view.info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  }
  sim2d::RenderedFrame render(bool masks = false) {
    sim2d::CameraRenderer renderer(scene);
    return renderer.render(scene, view, masks, 7);
  }
  sim2d::RenderScene scene;
  sim2d::CameraView view;
};

ColorTable learnedTable() { return ColorTable::load(kConfig + "/Learned/color_map.bin"); }

ColorMapParameters committedParameters() {
  ColorMapParameters parameters;
  const std::string file = kConfig + "/Default/ColorMap.yaml";
  ParameterReader::read(loadYamlFile(file), file, parameters);
  return parameters;
}

/// ColorMap with the learned table and the committed parameters on one frame.
struct ColorMapRun {
  ColorMapRun(const sim2d::RenderedFrame& frame, const CameraInfo& info, bool correction) {
    ColorMapParameters parameters = committedParameters();
    parameters.illumination.enabled = correction;
    module.setParameters(parameters);
    module.setTable(learnedTable());
    image.bgr = frame.bgr;
    matrix.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.35);
    matrix.valid = true;
    module.image.bind(image);
    module.camera_info.bind(info);
    module.camera_matrix.bind(matrix);
    module.update(segmentation);
    module.update(percept);
  }
  ColorMap module;
  CameraImage image;
  CameraMatrix matrix;
  ColorSegmentation segmentation;
  ColorObstaclePercept percept;
};

TEST(IlluminationCorrection, TheCommittedReferenceIsTheRenderedCarpetUnderTheLearnedLight) {
  Scene scene(1.2, sim2d::Lighting{});
  const sim2d::RenderedFrame frame = scene.render(true);
  const cv::Scalar carpet =
      cv::mean(frame.bgr, frame.class_mask == static_cast<std::uint8_t>(ColorClass::field_green));
  const ColorMapParameters parameters = committedParameters();
  ASSERT_EQ(parameters.illumination.reference_field_bgr.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(parameters.illumination.reference_field_bgr[static_cast<std::size_t>(k)], carpet[k],
                0.02 * carpet[k])
        << "channel " << k;
}

TEST(IlluminationCorrection, RecoversADimmedOrBrightenedTintedLightFromTheField) {
  const ColorTable table = learnedTable();
  const IlluminationCorrectionParameters parameters = committedParameters().illumination;
  sim2d::Lighting bright;
  bright.gain = 1.15;
  bright.color_cast = {0.95, 1.0, 1.06};
  for (const sim2d::Lighting& light : {dimmedTinted(), bright}) {
    Scene scene(1.2, light);
    const IlluminationEstimate estimate =
        estimateIllumination(parameters, table, scene.render().bgr);
    ASSERT_TRUE(estimate.field_seen);
    EXPECT_TRUE(estimate.applied);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(estimate.factors_bgr[k], 1.0 / (light.gain * light.color_cast[k]), 0.02)
          << "gain " << light.gain << " channel " << k;
  }
}

TEST(IlluminationCorrection, LeavesTheLightTheTableWasLearnedForAlone) {
  Scene scene(1.2, sim2d::Lighting{});
  const sim2d::RenderedFrame frame = scene.render();
  const ColorMapRun corrected(frame, scene.view.info, true);
  const ColorMapRun plain(frame, scene.view.info, false);
  EXPECT_FALSE(corrected.segmentation.illumination_corrected);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(corrected.segmentation.illumination_factors_bgr[k], 1.0, 0.01);
  EXPECT_EQ(cv::countNonZero(corrected.segmentation.labels != plain.segmentation.labels), 0);
  EXPECT_EQ(corrected.module.illuminationCorrectedFrames(), 0);
  ASSERT_EQ(corrected.percept.obstacles.size(), 1u);
}

TEST(IlluminationCorrection, ColorMapFindsARobotUnderADimmedTintedLightOnlyWithIt) {
  for (double distance_m : {0.8, 1.2, 2.0}) {
    Scene scene(distance_m, dimmedTinted());
    const sim2d::RenderedFrame frame = scene.render();
    const ColorMapRun corrected(frame, scene.view.info, true);
    const ColorMapRun plain(frame, scene.view.info, false);
    EXPECT_TRUE(plain.percept.obstacles.empty()) << distance_m << " m";
    EXPECT_TRUE(corrected.segmentation.illumination_corrected);
    EXPECT_EQ(corrected.module.illuminationCorrectedFrames(), 1);
    ASSERT_EQ(corrected.percept.obstacles.size(), 1u) << distance_m << " m";
    const double truth = std::hypot(distance_m, 0.1);
    EXPECT_NEAR(corrected.percept.obstacles[0].distance_m, truth, 0.15 * truth);
    EXPECT_NEAR(corrected.percept.obstacles[0].bearing_rad, std::atan2(0.1, distance_m), 0.05);
  }
}

TEST(IlluminationCorrection, WithoutAFieldInViewThereIsNoEstimateButAValidOutputAndACounter) {
  Scene scene(1.2, dimmedTinted());
  scene.scene.draw_field = false;  // a plain room floor: nothing to measure the light by
  const sim2d::RenderedFrame frame = scene.render();
  const ColorMapRun run(frame, scene.view.info, true);
  EXPECT_TRUE(run.segmentation.valid);
  EXPECT_TRUE(run.percept.image_processed);
  EXPECT_FALSE(run.segmentation.illumination_corrected);
  EXPECT_EQ(run.segmentation.illumination_factors_bgr, cv::Vec3d(1.0, 1.0, 1.0));
  EXPECT_EQ(run.module.framesWithoutFieldForIllumination(), 1);
  EXPECT_EQ(run.module.illuminationCorrectedFrames(), 0);
}

TEST(IlluminationCorrection, ParametersThatCannotWorkAreNamedAndChangeNothing) {
  IlluminationCorrectionParameters parameters;
  EXPECT_EQ(illuminationParameterProblem(parameters), "");
  parameters.reference_field_bgr = {49.3, 140.1};
  EXPECT_NE(illuminationParameterProblem(parameters).find("three numbers"), std::string::npos);
  const cv::Mat field(120, 160, CV_8UC3, cv::Scalar(40, 112, 45));
  EXPECT_FALSE(estimateIllumination(parameters, learnedTable(), field).field_seen);
  parameters.reference_field_bgr = {49.3, -1.0, 59.4};
  EXPECT_NE(illuminationParameterProblem(parameters).find("(0, 255]"), std::string::npos);
  parameters.reference_field_bgr = {49.3, 140.1, 59.4};
  parameters.max_correction = 0.5;
  EXPECT_NE(illuminationParameterProblem(parameters).find("max_correction"), std::string::npos);
}

}  // namespace
}  // namespace cuefusion
