#include "kestrel/perception/motion_voting.hpp"

#include <gtest/gtest.h>

#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/voxel_filter.hpp"
#include "synthetic_scene.hpp"

using namespace kestrel::perception;
using kestrel::PinholeCamera;

namespace {

const PinholeCamera kCam = PinholeCamera::d455_848x480();

ReferenceFrame reference_of(const test::Scene& scene, const Eigen::Isometry3d& T, double stamp) {
  ReferenceFrame r;
  r.stamp_s = stamp;
  r.T_world_camera = T;
  r.camera = kCam;
  r.depth_mm = scene.render(kCam, T);
  return r;
}

// The filtered points of a frame, as the pipeline would cluster them.
struct Frame {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> counts;
};

Frame filtered_frame(const test::Scene& scene, const Eigen::Isometry3d& T) {
  const auto pixels = scene.render(kCam, T);
  ProjectionConfig pc;
  std::vector<Eigen::Vector3f> raw;
  project_depth(test::view_of(pixels, kCam, 0.0), kCam, T, pc, &raw);
  Frame f;
  VoxelFilter({0.1, 2}).filter(raw, &f.points, &f.counts);
  return f;
}

// Indices of the points inside [lo, hi].
std::vector<std::uint32_t> inside(const Frame& f, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < f.points.size(); ++i) {
    if ((f.points[i].array() >= lo.array()).all() && (f.points[i].array() <= hi.array()).all()) out.push_back(i);
  }
  return out;
}

std::vector<std::uint32_t> all_of(const Frame& f) {
  std::vector<std::uint32_t> out(f.points.size());
  for (std::uint32_t i = 0; i < out.size(); ++i) out[i] = i;
  return out;
}

test::Cylinder person(double x, double y) { return {{x, y}, 0.25, 0.0, 1.8}; }

}  // namespace

TEST(MotionVoting, StaticBoxSeenFromAMovingCameraVotesStatic) {
  test::Scene scene;
  scene.boxes.push_back({{3.0, -0.3, 0.0}, {3.6, 0.3, 1.0}});
  const ReferenceFrame ref = reference_of(scene, test::level_camera({0, 0, 1.2}, 0.0), 0.0);
  const Frame now = filtered_frame(scene, test::level_camera({0.3, 0.1, 1.2}, 0.05));  // 0.3 s later
  const auto box = inside(now, {2.9f, -0.4f, 0.15f}, {3.7f, 0.4f, 1.1f});
  ASSERT_GT(box.size(), 100u);
  MotionVoter voter({});
  voter.set_reference(&ref);
  const VoteResult r = voter.vote(now.points, box, 0.3, nullptr);
  EXPECT_EQ(r.points, box.size());
  EXPECT_GT(r.voters, 0.9 * box.size());
  EXPECT_LT(r.dynamic_votes, 0.02 * r.voters);
}

TEST(MotionVoting, SidewaysWalkingCylinderVotesDynamic) {
  test::Scene before, after;
  before.cylinders.push_back(person(3.0, -0.5));
  after.cylinders.push_back(person(3.0, -0.2));  // 1 m/s for 0.3 s
  const Eigen::Isometry3d T = test::level_camera({0, 0, 1.2}, 0.0);
  const ReferenceFrame ref = reference_of(before, T, 0.0);
  const Frame now = filtered_frame(after, T);
  const auto body = inside(now, {2.6f, -0.6f, 0.15f}, {3.4f, 0.2f, 2.0f});
  ASSERT_GT(body.size(), 50u);
  MotionVoter voter({});
  voter.set_reference(&ref);
  // Its own old footprint (the visible surface 0.3 s ago) lets the trailing side, which lies
  // behind where the body was, vote too.
  const FootprintBox old{0.0, {2.875, -0.5, 0.975}, {0.125, 0.25, 0.825}};
  const VoteResult r = voter.vote(now.points, body, 0.3, &old);
  EXPECT_EQ(r.outside_fov, 0u);
  EXPECT_EQ(r.occluded, 0u);
  EXPECT_EQ(r.voters, body.size());
  // Where the new front overlaps the old one (a third of the width) the nearest old point is
  // within v_d delta = 6 cm: those vote static, the rest dynamic.
  EXPECT_GT(r.dynamic_votes, 0.7 * r.voters);
  EXPECT_LT(r.dynamic_votes, 0.95 * r.voters);
}

TEST(MotionVoting, PointsOutsideTheOldFieldOfViewDoNotVote) {
  test::Scene scene;
  scene.boxes.push_back({{3.0, -0.3, 0.0}, {3.6, 0.3, 1.0}});
  // 0.3 s ago the camera looked along +y; the box at +x was 90 degrees off its axis.
  const ReferenceFrame ref = reference_of(scene, test::level_camera({0, 0, 1.2}, M_PI / 2), 0.0);
  const Frame now = filtered_frame(scene, test::level_camera({0, 0, 1.2}, 0.0));
  const auto box = inside(now, {2.9f, -0.4f, 0.15f}, {3.7f, 0.4f, 1.1f});
  ASSERT_GT(box.size(), 50u);
  MotionVoter voter({});
  voter.set_reference(&ref);
  const VoteResult r = voter.vote(now.points, box, 0.3, nullptr);
  EXPECT_EQ(r.outside_fov, box.size());
  EXPECT_EQ(r.voters, 0u);
  EXPECT_EQ(r.dynamic_votes, 0u);

  // Turned by half a field of view only: points in the overlap vote, the rest do not.
  const ReferenceFrame half = reference_of(scene, test::level_camera({0, 0, 1.2}, 0.72), 0.0);
  voter.set_reference(&half);
  const auto everything = all_of(now);
  const VoteResult h = voter.vote(now.points, everything, 0.3, nullptr);
  EXPECT_GT(h.outside_fov, 0u);
  EXPECT_GT(h.voters, 0u);
  for (std::uint32_t i : everything) {
    // Each point individually: it may vote iff it projects into the old image.
    const Eigen::Vector3d q = half.T_world_camera.inverse() * now.points[i].cast<double>();
    double u, v;
    const bool seen = kCam.project(q, &u, &v) && std::lround(u) >= 0 && std::lround(u) < kCam.width &&
                      std::lround(v) >= 0 && std::lround(v) < kCam.height && q.z() >= 0.3 + 0.06 &&
                      q.z() <= 6.0 - 0.06;
    const VoteResult one = voter.vote(now.points, {i}, 0.3, nullptr);
    EXPECT_EQ(one.outside_fov == 0, seen) << i;
  }
}

TEST(MotionVoting, PointsHiddenAtTheReferenceTimeDoNotVote) {
  // A person stood in front of a static box 0.3 s ago and has walked aside since.
  test::Scene before, after;
  before.boxes.push_back({{4.0, -0.8, 0.0}, {4.4, 0.8, 1.6}});
  after.boxes = before.boxes;
  before.cylinders.push_back(person(3.0, 0.0));
  after.cylinders.push_back(person(3.0, 0.6));
  const Eigen::Isometry3d T = test::level_camera({0, 0, 1.2}, 0.0);
  const ReferenceFrame ref = reference_of(before, T, 0.0);
  const Frame now = filtered_frame(after, T);
  const auto box = inside(now, {3.9f, -0.9f, 0.15f}, {4.5f, 0.9f, 1.7f});
  ASSERT_GT(box.size(), 100u);

  MotionVoter voter({});
  voter.set_reference(&ref);
  const VoteResult r = voter.vote(now.points, box, 0.3, nullptr);
  EXPECT_GT(r.occluded, 20u);  // the patch the person hid
  EXPECT_LT(r.dynamic_votes, 0.02 * r.voters);

  // Without the occlusion test those points would have voted dynamic.
  VotingConfig no_occlusion;
  no_occlusion.occlusion_margin_m = 100.0;
  MotionVoter careless(no_occlusion);
  careless.set_reference(&ref);
  const VoteResult c = careless.vote(now.points, box, 0.3, nullptr);
  EXPECT_EQ(c.occluded, 0u);
  EXPECT_GE(c.dynamic_votes, r.occluded / 2);
}

TEST(MotionVoting, SelfOcclusionLetsARecedingBodyVoteThroughItsHistory) {
  // Walking straight away from the camera: every current point lies behind the body's own
  // surface of 0.3 s ago, so the plain occlusion test excludes them all.
  test::Scene before, after;
  before.cylinders.push_back(person(3.0, 0.0));
  after.cylinders.push_back(person(3.3, 0.0));
  const Eigen::Isometry3d T = test::level_camera({0, 0, 1.2}, 0.0);
  const ReferenceFrame ref = reference_of(before, T, 0.0);
  const Frame now = filtered_frame(after, T);
  const auto body = inside(now, {2.9f, -0.4f, 0.15f}, {3.7f, 0.4f, 2.0f});
  ASSERT_GT(body.size(), 50u);
  MotionVoter voter({});
  voter.set_reference(&ref);
  const VoteResult plain = voter.vote(now.points, body, 0.3, nullptr);
  EXPECT_GT(plain.occluded, 0.9 * body.size());

  // The track's footprint at the reference frame: the old body's visible surface box.
  const FootprintBox old{0.0, {2.87, 0.0, 0.975}, {0.13, 0.25, 0.825}};
  const VoteResult tracked = voter.vote(now.points, body, 0.3, &old);
  EXPECT_GT(tracked.self_occluded, 0.9 * body.size());
  EXPECT_GT(tracked.dynamic_votes, 0.8 * tracked.voters);
}

TEST(MotionVoting, DepthImageIndexAndKdTreeGiveTheSameVotes) {
  // Several scenes and motions; every point of the frame votes through both indexes.
  struct Case {
    test::Scene before, after;
    Eigen::Isometry3d T_before, T_after;
  };
  std::vector<Case> cases(3);
  cases[0].before.boxes.push_back({{3.0, -1.0, 0.0}, {3.5, 0.2, 1.3}});
  cases[0].before.cylinders.push_back(person(2.5, 0.8));
  cases[0].after = cases[0].before;
  cases[0].after.cylinders[0] = person(2.6, 0.5);
  cases[0].T_before = test::level_camera({0, 0, 1.2}, 0.0);
  cases[0].T_after = test::level_camera({0.2, 0.05, 1.25}, 0.1);
  cases[1] = cases[0];
  cases[1].after.cylinders[0] = person(3.4, 0.8);  // receding
  cases[2].before.boxes.push_back({{1.5, -2.0, 0.0}, {4.5, -1.6, 2.0}});
  cases[2].before.cylinders.push_back(person(2.0, -1.0));
  cases[2].after = cases[2].before;
  cases[2].after.cylinders[0] = person(2.0, -0.7);
  cases[2].T_before = test::level_camera({0, 0, 1.0}, -0.3);
  cases[2].T_after = test::level_camera({0, 0, 1.0}, -0.1);

  for (int stride : {1, 2}) {
    for (const Case& c : cases) {
      const ReferenceFrame ref = reference_of(c.before, c.T_before, 0.0);
      const Frame now = filtered_frame(c.after, c.T_after);
      VotingConfig image_cfg;
      image_cfg.reference_stride = stride;
      VotingConfig tree_cfg = image_cfg;
      tree_cfg.index = VotingConfig::Index::kKdTree;
      MotionVoter image(image_cfg), tree(tree_cfg);
      image.set_reference(&ref);
      tree.set_reference(&ref);
      std::uint32_t dynamic = 0;
      for (std::uint32_t i = 0; i < now.points.size(); ++i) {
        const VoteResult a = image.vote(now.points, {i}, 0.3, nullptr);
        const VoteResult b = tree.vote(now.points, {i}, 0.3, nullptr);
        ASSERT_EQ(a.voters, b.voters);
        EXPECT_EQ(a.dynamic_votes, b.dynamic_votes) << "point " << i << " stride " << stride;
        dynamic += a.dynamic_votes;
      }
      EXPECT_GT(dynamic, 5u);  // the comparison covered both answers
    }
  }
}
