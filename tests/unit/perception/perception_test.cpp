// The whole pipeline on synthetic scenes: classification over time, outputs, bad input.
#include "kestrel/perception/perception.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>

#include "synthetic_scene.hpp"

using namespace kestrel::perception;
using kestrel::PinholeCamera;

namespace {

const PinholeCamera kCam = PinholeCamera::d455_848x480();

PerceptionConfig shipped_config() {
  kestrel::Config file = kestrel::Config::from_file(std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml");
  PerceptionConfig c = load_perception_config(file);
  file.finish();
  // The tests mount the camera at the body origin, looking forward.
  c.T_body_camera = kestrel::camera_extrinsic(Eigen::Vector3d::Zero(), 0, 0, 0);
  return c;
}

StampedPose body_pose(double t, const Eigen::Vector3d& p, double yaw) {
  return {t, p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

// A scripted run: the body follows pose(t) (odometry at 100 Hz), the world is scene(t),
// frames at 30 Hz; after each processed frame, inspect(t, perception).
struct ScriptedRun {
  std::function<void(double, Eigen::Vector3d*, double*)> pose;  // position, yaw
  std::function<test::Scene(double)> scene;
  double duration_s = 3.0;

  void go(Perception& perception, const std::function<void(double, const Perception&)>& inspect) const {
    double next_odometry = 0.0;
    for (int k = 0; k / 30.0 <= duration_s; ++k) {
      const double t = k / 30.0;
      while (next_odometry <= t + 0.02) {  // odometry runs a little ahead of the image
        Eigen::Vector3d p;
        double yaw;
        pose(next_odometry, &p, &yaw);
        perception.add_odometry(body_pose(next_odometry, p, yaw));
        next_odometry += 0.01;
      }
      Eigen::Vector3d p;
      double yaw;
      pose(t, &p, &yaw);
      const auto pixels = scene(t).render(kCam, test::level_camera(p, yaw));
      ASSERT_EQ(perception.process(test::view_of(pixels, kCam, t), kCam), FrameStatus::kOk) << t;
      inspect(t, perception);
    }
  }
};

// The cluster (and its track) nearest to a point, or nullptr.
const ClusterInfo* cluster_near(const Perception& p, const Eigen::Vector3d& x, double within) {
  const ClusterInfo* best = nullptr;
  double d_best = within;
  for (const ClusterInfo& c : p.clusters()) {
    const double d = (c.measurement.center - x).head<2>().norm();
    if (d < d_best) {
      d_best = d;
      best = &c;
    }
  }
  return best;
}

const Track* track_by_id(const Perception& p, std::uint32_t id) {
  for (const Track& t : p.tracks())
    if (t.id == id) return &t;
  return nullptr;
}

}  // namespace

TEST(Perception, ShippedConfigurationHoldsThePapersTimesAndSpeed) {
  // l_abs and l_rel differ from the paper's 100 / 0.8 on purpose (votes are cast per voxel
  // here; config/perception.yaml and the README say why), the rest are §V's.
  const PerceptionConfig c = shipped_config();
  EXPECT_DOUBLE_EQ(c.classify.reference_delay_s, 0.3);       // xi
  EXPECT_DOUBLE_EQ(c.classify.voting.dynamic_speed_mps, 0.2);  // v_d
  EXPECT_DOUBLE_EQ(c.classify.horizon_s, 0.3);               // t_h
  EXPECT_EQ(c.tracking.association, TrackerConfig::Association::kPropagated);
}

TEST(Perception, ConfigurationErrorsNameTheKey) {
  const std::string path = std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml";
  kestrel::Config bad = kestrel::Config::from_file(path);
  bad.apply_override("cluster.eps_m=0.05");  // below the voxel size
  try {
    load_perception_config(bad);
    FAIL() << "accepted eps below the voxel size";
  } catch (const kestrel::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster.eps_m"), std::string::npos) << e.what();
  }
  kestrel::Config wrong = kestrel::Config::from_file(path);
  wrong.apply_override("tracking.association=nearest");
  EXPECT_THROW(load_perception_config(wrong), kestrel::ConfigError);
  kestrel::Config range = kestrel::Config::from_file(path);
  range.apply_override("classify.votes_rel=1.5");
  EXPECT_THROW(load_perception_config(range), kestrel::ConfigError);
}

TEST(Perception, StaticBoxSeenFromAMovingCameraIsClassifiedStatic) {
  Perception perception(shipped_config());
  ScriptedRun run;
  // Forward at 0.8 m/s while the heading sways by +-0.2 rad.
  run.pose = [](double t, Eigen::Vector3d* p, double* yaw) {
    *p = Eigen::Vector3d(0.8 * t, 0.1 * std::sin(t), 1.2);
    *yaw = 0.2 * std::sin(1.5 * t);
  };
  run.scene = [](double) {
    test::Scene s;
    s.boxes.push_back({{4.5, -0.6, 0.0}, {5.1, 0.6, 1.2}});
    s.boxes.push_back({{5.5, 1.5, 0.0}, {6.0, 2.3, 2.0}});
    return s;
  };
  std::uint32_t box_id = 0;
  run.go(perception, [&](double t, const Perception& p) {
    for (const Track& track : p.tracks()) EXPECT_NE(track.classification.current(), PointClass::kDynamic) << t;
    const ClusterInfo* box = cluster_near(p, {4.9, 0.0, 0.6}, 0.8);
    ASSERT_NE(box, nullptr) << t;
    if (box_id == 0) box_id = box->track_id;
    EXPECT_EQ(box->track_id, box_id) << "the box kept its track";
    EXPECT_TRUE(p.obstacles().obstacles.empty()) << "static tracks are not published as ellipsoids";
  });
  const Track* box = track_by_id(perception, box_id);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->classification.current(), PointClass::kStatic);
  // The scan marks its points static; the sensor origin is the camera's.
  std::size_t static_points = 0;
  for (PointClass c : perception.scan().classes) static_points += c == PointClass::kStatic;
  EXPECT_GT(static_points, 50u);
  EXPECT_NEAR(perception.scan().sensor_origin.x(), 0.8 * 3.0, 1e-6);
}

TEST(Perception, WalkingCylinderIsDynamicWithinTdPlusDeltaOfEnteringTheView) {
  const PerceptionConfig config = shipped_config();
  Perception perception(config);
  ScriptedRun run;
  run.duration_s = 4.0;
  run.pose = [](double t, Eigen::Vector3d* p, double* yaw) {
    *p = Eigen::Vector3d(0.3 * t, 0.0, 1.2);  // creeping forward
    *yaw = 0.0;
  };
  // Walks across at 1.2 m/s from y = -5.5 (outside the view, which at x = 4 spans |y| < 4).
  auto centre = [](double t) { return Eigen::Vector3d(4.0, -5.5 + 1.2 * t, 0.9); };
  run.scene = [&](double t) {
    test::Scene s;
    s.cylinders.push_back({centre(t).head<2>(), 0.25, 0.0, 1.8});
    s.boxes.push_back({{6.0, 1.0, 0.0}, {6.5, 2.0, 1.0}});
    return s;
  };
  double entered = -1, dynamic_at = -1;
  std::uint32_t id = 0;
  run.go(perception, [&](double t, const Perception& p) {
    const ClusterInfo* c = cluster_near(p, centre(t), 0.6);
    if (c == nullptr) return;
    if (entered < 0) {
      entered = t;
      id = c->track_id;
    }
    EXPECT_EQ(c->track_id, id) << "one identity from entry on, t = " << t;
    const Track* track = track_by_id(p, id);
    if (dynamic_at < 0 && track->classification.current() == PointClass::kDynamic) dynamic_at = t;
  });
  ASSERT_GT(entered, 0.5);
  ASSERT_GT(dynamic_at, 0.0);
  EXPECT_LE(dynamic_at - entered, config.classify.horizon_s + config.classify.reference_delay_s + 1e-6)
      << "entered " << entered << " dynamic " << dynamic_at;

  // It is published as a moving ellipsoid near the truth, carrying its history.
  const ObstacleArray& out = perception.obstacles();
  ASSERT_EQ(out.obstacles.size(), 1u);
  const Obstacle& o = out.obstacles[0];
  EXPECT_EQ(o.id, id);
  EXPECT_TRUE(o.class_final);
  EXPECT_FALSE(o.lost);
  EXPECT_LT((o.position - centre(4.0)).norm(), 0.1);
  EXPECT_LT((o.velocity - Eigen::Vector3d(0, 1.2, 0)).norm(), 0.2);
  EXPECT_NEAR(o.semi_axes.x(), 0.25, 0.06);
  EXPECT_NEAR(o.semi_axes.z(), 0.9, 0.06);
  EXPECT_DOUBLE_EQ(o.inflation_m, config.output.inflation_m);
  // Heading follows the velocity (+y): yaw 90 degrees.
  EXPECT_NEAR((o.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 0.1);
  ASSERT_GT(o.history.size(), 20u);
  for (std::size_t k = 1; k < o.history.size(); ++k) EXPECT_GT(o.history[k].stamp_s, o.history[k - 1].stamp_s);
  EXPECT_GE(o.history.front().stamp_s, 4.0 - config.tracking.history_s - 1e-9);
  EXPECT_NEAR(o.history.back().center_m.y(), centre(4.0).y(), 0.3);
  EXPECT_TRUE(o.ellipsoid(4.0).contains(centre(4.0), 4.0));
  std::size_t dynamic_points = 0;
  for (PointClass c : perception.scan().classes) dynamic_points += c == PointClass::kDynamic;
  EXPECT_GT(dynamic_points, 30u);
}

TEST(Perception, BadFramesAreCountedAndSkippedAndTheNextGoodFrameIsProcessed) {
  Perception perception(shipped_config());
  for (int k = 0; k <= 160; ++k) {
    if (k > 100 && k < 120) continue;  // an odometry gap from 1.0 to 1.2 s
    perception.add_odometry(body_pose(0.01 * k, {0, 0, 1.2}, 0.0));
  }
  test::Scene scene;
  scene.boxes.push_back({{3, -0.5, 0}, {3.5, 0.5, 1.5}});
  const auto good = scene.render(kCam, test::level_camera({0, 0, 1.2}, 0.0));
  ASSERT_EQ(perception.process(test::view_of(good, kCam, 0.5), kCam), FrameStatus::kOk);
  const std::size_t tracks = perception.tracks().size();
  ASSERT_GT(tracks, 0u);

  const std::vector<std::uint16_t> zeros(good.size(), 0);
  std::vector<std::uint16_t> garbage(good.size());
  std::mt19937 rng(1);
  for (auto& d : garbage) d = static_cast<std::uint16_t>(rng());
  PinholeCamera small = kCam;
  small.width = 640;
  PinholeCamera broken = kCam;
  broken.fx = std::numeric_limits<double>::quiet_NaN();
  DepthImageView short_buffer = test::view_of(good, kCam, 0.55);
  short_buffer.size_bytes /= 2;

  EXPECT_EQ(perception.process(test::view_of(zeros, kCam, 0.6), kCam), FrameStatus::kNoDepth);
  EXPECT_EQ(perception.process(test::view_of(garbage, kCam, 0.6), kCam), FrameStatus::kGarbageDepth);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 0.6), small), FrameStatus::kImageSizeMismatch);
  EXPECT_EQ(perception.process(short_buffer, kCam), FrameStatus::kImageSizeMismatch);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 0.6), broken), FrameStatus::kBadCameraInfo);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 0.4), kCam), FrameStatus::kStampNotIncreasing);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 0.5), kCam), FrameStatus::kStampNotIncreasing);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, std::numeric_limits<double>::quiet_NaN()), kCam),
            FrameStatus::kStampNotIncreasing);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 1.1), kCam), FrameStatus::kPoseGap);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 2.5), kCam), FrameStatus::kPoseTooNew);
  EXPECT_EQ(perception.tracks().size(), tracks) << "a skipped frame changes no state";
  EXPECT_EQ(perception.health().frames_processed, 1u);

  EXPECT_EQ(perception.process(test::view_of(good, kCam, 0.6), kCam), FrameStatus::kOk);
  EXPECT_EQ(perception.process(test::view_of(good, kCam, 1.5), kCam), FrameStatus::kOk);
  std::map<std::string, std::uint64_t> counters;
  for (const auto& [name, value] : perception.health().counters()) counters[name] = value;
  EXPECT_EQ(counters.at("frames_received"), 13u);
  EXPECT_EQ(counters.at("frames_processed"), 3u);
  EXPECT_EQ(counters.at("frames_dropped"), 10u);
  EXPECT_EQ(counters.at("dropped_no_depth"), 1u);
  EXPECT_EQ(counters.at("dropped_garbage_depth"), 1u);
  EXPECT_EQ(counters.at("dropped_image_size_mismatch"), 2u);
  EXPECT_EQ(counters.at("dropped_bad_camera_info"), 1u);
  EXPECT_EQ(counters.at("dropped_stamp_not_increasing"), 3u);
  EXPECT_EQ(counters.at("dropped_pose_gap"), 1u);
  EXPECT_EQ(counters.at("dropped_pose_too_new"), 1u);
  // Timings exist for every stage of the processed frames.
  for (const auto& [stage, p] : perception.health().timings()) EXPECT_EQ(p.count, 3u) << stage;
}

TEST(Perception, AClockJumpingBackResetsTracksAndOdometry) {
  Perception perception(shipped_config());
  test::Scene scene;
  scene.boxes.push_back({{3, -0.5, 0}, {3.5, 0.5, 1.5}});
  const auto good = scene.render(kCam, test::level_camera({0, 0, 1.2}, 0.0));
  for (int k = 0; k <= 200; ++k) perception.add_odometry(body_pose(10.0 + 0.01 * k, {0, 0, 1.2}, 0.0));
  ASSERT_EQ(perception.process(test::view_of(good, kCam, 11.0), kCam), FrameStatus::kOk);
  const std::uint32_t first_id = perception.tracks().front().id;
  // The simulator restarts at t = 0: odometry and frames both go back 10 s.
  for (int k = 0; k <= 100; ++k) perception.add_odometry(body_pose(0.01 * k, {0, 0, 1.2}, 0.0));
  ASSERT_EQ(perception.process(test::view_of(good, kCam, 0.5), kCam), FrameStatus::kOk);
  EXPECT_EQ(perception.health().time_resets, 1u);
  EXPECT_EQ(perception.health().odometry_resets, 1u);
  EXPECT_NE(perception.tracks().front().id, first_id) << "tracks of the old run were forgotten";
}
