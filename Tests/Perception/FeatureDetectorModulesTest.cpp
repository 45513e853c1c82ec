#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "Framework/Error.h"
#include "Framework/Math/CameraGeometry.h"
#include "Modules/Perception/DoGSIFTDetector/DoGSIFTDetector.h"
#include "Modules/Perception/Features/DatabaseTraining.h"
#include "Modules/Perception/Features/DogSiftExtractor.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"
#include "Modules/Perception/FernDetector/FernDetector.h"
#include "Modules/Perception/MSERSIFTDetector/MSERSIFTDetector.h"
#include "Tests/Perception/FeatureTestImages.h"

namespace cuefusion {
namespace {

using features::LabelledImage;

/// Training set: the textured object at several places on several backgrounds, plus
/// backgrounds without it.
std::vector<LabelledImage> trainingImages() {
  std::vector<LabelledImage> images;
  for (int i = 0; i < 6; ++i) {
    cv::Mat grey = features::test::makeBackground(100 + i);
    const cv::Rect box =
        features::test::pasteObject(grey, 40 + 90 * i, 60 + 20 * (i % 3), 0.9 + 0.05 * i);
    images.push_back({features::test::toBgr(grey), {box}, {}, {}});
    images.push_back({features::test::toBgr(features::test::makeBackground(200 + i)), {}, {}, {}});
  }
  return images;
}

struct Scene {
  CameraImage image;
  CameraInfo info = makeCameraInfo(640, 480, 58.0 * std::numbers::pi / 180.0);
  CameraMatrix camera;
  cv::Rect object;
  Scene() {
    camera.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.35);
    camera.valid = true;
    cv::Mat grey = features::test::makeBackground(999);    // a background not trained on
    object = features::test::pasteObject(grey, 420, 150);  // right of the image centre
    image.bgr = features::test::toBgr(grey);
  }
};

template <class M>
void bindInputs(M& module, const Scene& scene) {
  // The pasted texture is not a 0.58 m robot standing on the ground, so the ground-point and
  // known-height distances of its box cannot agree: this test is about where it is found.
  auto parameters = module.parameters();
  parameters.location.max_distance_disagreement = 1e9;
  module.setParameters(parameters);
  module.image.bind(scene.image);
  module.info.bind(scene.info);
  module.camera.bind(scene.camera);
}

void expectObstacleAtObject(const FeatureObstaclePercept& percept, const Scene& scene) {
  ASSERT_TRUE(percept.image_processed);
  ASSERT_FALSE(percept.obstacles.empty())
      << percept.features << " features, " << percept.obstacle_matches << " obstacle matches";
  const ImageObstacle& best = percept.obstacles.front();
  const cv::Rect box(best.x_px, best.y_px, best.width_px, best.height_px);
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  EXPECT_TRUE(scene.object.contains(centre)) << "box " << box << " object " << scene.object;
  // Right of the image centre: negative (right) bearing; in front, at a finite distance.
  EXPECT_LT(best.bearing_rad, 0.0);
  EXPECT_GT(best.distance_m, 0.0);
  EXPECT_TRUE(std::isfinite(best.distance_m));
  EXPECT_GE(best.score, 5.0);
  // One object, one obstacle: fragments on it merge, the background yields none.
  EXPECT_EQ(percept.obstacles.size(), 1u);
}

TEST(MSERSIFTDetectorTest, FindsTheTexturedObjectWhereItIs) {
  features::MserSiftParameters extraction;
  extraction.k = 0.5;  // windows about the size of the blobs, for this small synthetic texture
  features::MserSiftExtractor extractor(extraction);
  features::DatabaseTrainingReport report;
  auto db = features::trainDescriptorDatabase(extractor, trainingImages(), {}, &report);
  EXPECT_GT(report.obstacle_features, 50);
  EXPECT_GT(report.background_features, 50);
  EXPECT_GT(db.calibration.samples, 0);
  MSERSIFTDetector detector;
  detector.setDatabase(db);
  const Scene scene;
  bindInputs(detector, scene);
  FeatureObstaclePercept percept;
  detector.update(percept);
  expectObstacleAtObject(percept, scene);
  EXPECT_EQ(detector.counters().processed, 1);
}

TEST(DoGSIFTDetectorTest, FindsTheTexturedObjectWhereItIs) {
  features::DogSiftExtractor extractor;
  auto db = features::trainDescriptorDatabase(extractor, trainingImages(), {});
  DoGSIFTDetector detector;
  detector.setDatabase(db);
  const Scene scene;
  bindInputs(detector, scene);
  FeatureObstaclePercept percept;
  detector.update(percept);
  expectObstacleAtObject(percept, scene);
}

TEST(FernDetectorTest, FindsTheTexturedObjectWhereItIs) {
  features::FernParameters p;
  p.training_views = 10;
  features::FernClassifier ferns(p);
  ferns.train(trainingImages());
  ASSERT_FALSE(ferns.empty());
  FernDetector detector;
  detector.setClassifier(ferns);
  const Scene scene;
  bindInputs(detector, scene);
  FeatureObstaclePercept percept;
  detector.update(percept);
  expectObstacleAtObject(percept, scene);
}

TEST(FernDetectorTest, TrainingIsDeterministicAndSurvivesSaveLoad) {
  features::FernParameters p;
  p.training_views = 3;
  p.ferns = 10;
  features::FernClassifier a(p), b(p);
  a.train(trainingImages());
  b.train(trainingImages());
  const auto file = std::filesystem::path(CUEFUSION_TEST_BINARY_DIR) / "fern_test_model.bin";
  a.save(file);
  features::FernClassifier loaded = features::FernClassifier::load(file);
  std::filesystem::remove(file);
  const Scene scene;
  const cv::Mat grey = features::toGrey(scene.image.bgr);
  const auto da = a.detect(grey), db = b.detect(grey), dl = loaded.detect(grey);
  EXPECT_EQ(da.log_odds, db.log_odds);
  EXPECT_EQ(da.log_odds, dl.log_odds);
}

/// Bad input never crashes: a valid empty percept, image_processed false, and a counter.
template <class M>
void expectDegraded(M& detector, const Scene& scene) {
  FeatureObstaclePercept percept;
  detector.update(percept);  // no database or model yet
  EXPECT_FALSE(percept.image_processed);
  EXPECT_TRUE(percept.obstacles.empty());
  EXPECT_EQ(detector.counters().missing_model, 1);
  (void)scene;
}

TEST(FeatureDetectorBadInputTest, MissingModelsEmptyAndWrongImages) {
  Scene scene;
  {
    MSERSIFTDetector d;
    bindInputs(d, scene);
    expectDegraded(d, scene);
  }
  {
    DoGSIFTDetector d;
    bindInputs(d, scene);
    expectDegraded(d, scene);
  }
  {
    FernDetector d;
    bindInputs(d, scene);
    expectDegraded(d, scene);
  }
  // With a database: empty, wrong-size and wrong-type images.
  features::MserSiftExtractor extractor;
  MSERSIFTDetector detector;
  detector.setDatabase(features::trainDescriptorDatabase(extractor, trainingImages(), {}));
  CameraImage empty;
  CameraImage small;
  small.bgr = cv::Mat(240, 320, CV_8UC3, cv::Scalar(1, 2, 3));
  CameraImage floating;
  floating.bgr = cv::Mat(480, 640, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  detector.info.bind(scene.info);
  detector.camera.bind(scene.camera);
  for (const CameraImage* image : {&empty, &small, &floating}) {
    detector.image.bind(*image);
    FeatureObstaclePercept percept;
    detector.update(percept);
    EXPECT_FALSE(percept.image_processed);
    EXPECT_TRUE(percept.obstacles.empty());
    EXPECT_EQ(percept.features, 0);
  }
  EXPECT_EQ(detector.counters().empty_image, 1);
  EXPECT_EQ(detector.counters().bad_image, 2);
  EXPECT_EQ(detector.counters().processed, 0);
  // An invalid camera matrix: the frame is processed, obstacles without a distance are
  // dropped and counted.
  CameraMatrix invalid;
  detector.image.bind(scene.image);
  detector.camera.bind(invalid);
  FeatureObstaclePercept percept;
  detector.update(percept);
  EXPECT_TRUE(percept.image_processed);
  EXPECT_TRUE(percept.obstacles.empty());
}

TEST(FeatureDetectorBadInputTest, WrongDatabaseKindIsAClearError) {
  features::DescriptorDatabase db;
  db.kind = "dog_sift";
  MSERSIFTDetector detector;
  try {
    detector.setDatabase(db, "some_file.bin");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("some_file.bin"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mser_sift"), std::string::npos);
  }
}

TEST(FeatureDetectorBadInputTest, MissingDatabaseFileDegradesAtStart) {
  MSERSIFTDetector detector;
  MSERSIFTDetectorParameters p;
  p.database = "no_such_database.bin";
  detector.setParameters(p);
  ModuleContext context;
  context.paths.root = std::filesystem::path(CUEFUSION_TEST_BINARY_DIR) / "no_config";
  EXPECT_NO_THROW(detector.start(context));
  Scene scene;
  bindInputs(detector, scene);
  FeatureObstaclePercept percept;
  detector.update(percept);
  EXPECT_FALSE(percept.image_processed);
  EXPECT_EQ(detector.counters().missing_model, 1);
}

TEST(FeatureDetectorBadInputTest, StartLoadsTheLearnedDatabaseAndRejectsCorruptOnes) {
  const auto root = std::filesystem::path(CUEFUSION_TEST_BINARY_DIR) / "feature_start_config";
  std::filesystem::create_directories(root / "Learned");
  features::MserSiftExtractor extractor;
  const auto db = features::trainDescriptorDatabase(extractor, trainingImages(), {});
  const auto file = root / "Learned" / "mser_sift_database.bin";
  db.save(file);
  ModuleContext context;
  context.paths.root = root;
  MSERSIFTDetector detector;
  detector.start(context);
  Scene scene;
  bindInputs(detector, scene);
  FeatureObstaclePercept percept;
  detector.update(percept);
  EXPECT_TRUE(percept.image_processed);
  EXPECT_GT(percept.features, 0);
  // One flipped byte: a clear error at start-up naming the file, not a silently wrong model.
  std::string bytes(std::filesystem::file_size(file), '\0');
  std::ifstream(file, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes[bytes.size() / 3] = static_cast<char>(bytes[bytes.size() / 3] ^ 0x01);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  MSERSIFTDetector fresh;
  try {
    fresh.start(context);
    ADD_FAILURE() << "no error for a corrupt database";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace cuefusion
