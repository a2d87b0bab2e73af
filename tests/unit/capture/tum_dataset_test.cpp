#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "kestrel/capture/tum_dataset.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

using test::ScratchDir;
using test::write_text;

TEST(TumDataset, DepthIndexKeepsGoodLinesAndNamesTheBadOnes) {
  ScratchDir dir;
  write_text(dir / "depth.txt",
             "# depth maps\n"
             "# file: 'rgbd_dataset_freiburg1_xyz.bag'\n"
             "# timestamp filename\n"
             "1305031102.160407 depth/1305031102.160407.png\n"
             "1305031102.194330 depth/1305031102.194330.png\r\n"  // CRLF
             "\n"
             "not-a-stamp depth/x.png\n"                           // line 7: does not parse
             "1305031102.226738\n"                                 // line 8: no file name
             "1305031102.100000 depth/early.png\n"                 // line 9: back in time
             "1305031102.194330 depth/same.png\n"                  // line 10: same stamp
             "  1305031102.262886   depth/1305031102.262886.png  \n");
  std::vector<IndexProblem> problems;
  const auto entries = read_tum_depth_index(dir / "depth.txt", &problems);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].stamp_ns, 1305031102160407000LL);
  EXPECT_EQ(entries[0].file, "depth/1305031102.160407.png");
  EXPECT_EQ(entries[0].where, "depth.txt:4");
  EXPECT_EQ(entries[1].stamp_ns, 1305031102194330000LL);
  EXPECT_EQ(entries[1].file, "depth/1305031102.194330.png");
  EXPECT_EQ(entries[2].stamp_ns, 1305031102262886000LL);
  EXPECT_EQ(entries[2].file, "depth/1305031102.262886.png");

  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].counter, "index_lines_unparsable");
  EXPECT_NE(problems[0].message.find("depth.txt:7: cannot parse 'not-a-stamp depth/x.png'"), std::string::npos)
      << problems[0].message;
  EXPECT_EQ(problems[1].counter, "index_lines_unparsable");
  EXPECT_NE(problems[1].message.find("depth.txt:8"), std::string::npos);
  EXPECT_EQ(problems[2].counter, "index_lines_out_of_order");
  EXPECT_NE(problems[2].message.find("depth.txt:9: timestamp 1305031102.100000 is not after the previous frame's (depth.txt:5)"),
            std::string::npos)
      << problems[2].message;
  EXPECT_EQ(problems[3].counter, "index_lines_out_of_order");
  EXPECT_NE(problems[3].message.find("depth.txt:10"), std::string::npos);
}

TEST(TumDataset, MissingIndexNamesTheFile) {
  ScratchDir dir;
  std::vector<IndexProblem> problems;
  try {
    read_tum_depth_index(dir / "depth.txt", &problems);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir / "depth.txt" + ": cannot open");
  }
}

TEST(TumDataset, TrajectoryQuaternionOrderIsXyzw) {
  ScratchDir dir;
  // 90 degrees about z: q = (x, y, z, w) = (0, 0, sin 45, cos 45).
  const double s = std::sqrt(0.5);
  write_text(dir / "groundtruth.txt",
             "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n"
             "1305031098.6659 1.3563 0.6305 1.6380 0 0 " + std::to_string(s) + " " + std::to_string(s) + "\n"
             "1305031098.6758 1.3 0.6 1.6 0 0 0 2\n"     // not unit: normalised (norm 2 is too far: skipped)
             "1305031098.6858 1.3 0.6 1.6 0 0 0 1.0001\n"  // near unit: normalised
             "1305031098.6958 1.3 0.6 1.6 0 0 0\n"          // 7 fields
             "1305031098.6000 1.3 0.6 1.6 0 0 0 1\n");      // back in time
  std::vector<IndexProblem> problems;
  const auto poses = read_tum_trajectory(dir / "groundtruth.txt", &problems);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_ns, 1305031098665900000LL);
  EXPECT_NEAR(poses[0].T_dataset_tracked.translation().x(), 1.3563, 1e-15);
  EXPECT_NEAR(poses[0].T_dataset_tracked.translation().y(), 0.6305, 1e-15);
  EXPECT_NEAR(poses[0].T_dataset_tracked.translation().z(), 1.6380, 1e-15);
  // The tracked frame's x axis points along the dataset's +y.
  const Eigen::Vector3d x_axis = poses[0].T_dataset_tracked.linear().col(0);
  EXPECT_NEAR(x_axis.x(), 0.0, 1e-6);
  EXPECT_NEAR(x_axis.y(), 1.0, 1e-6);
  EXPECT_TRUE(poses[1].T_dataset_tracked.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].message.find("groundtruth.txt:4: quaternion norm 2"), std::string::npos) << problems[0].message;
  EXPECT_NE(problems[1].message.find("groundtruth.txt:6: cannot parse"), std::string::npos) << problems[1].message;
  EXPECT_EQ(problems[2].counter, "index_lines_out_of_order");
}

TEST(TumDataset, WrittenLinesReadBack) {
  ScratchDir dir;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -2.5, 1.0 / 3.0);
  write_text(dir / "depth.txt", tum_depth_line(1305031102160407000LL, "depth/a.png") + "\n" +
                                    tum_depth_line(1305031102160407001LL, "depth/b.png") + "\n");
  write_text(dir / "groundtruth.txt", tum_pose_line(1305031102160407000LL, T) + "\n");
  std::vector<IndexProblem> problems;
  const auto d = read_tum_depth_index(dir / "depth.txt", &problems);
  const auto p = read_tum_trajectory(dir / "groundtruth.txt", &problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].stamp_ns, 1305031102160407000LL);
  EXPECT_EQ(d[1].stamp_ns, 1305031102160407001LL);  // not a whole microsecond: written with 9 decimals
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].T_dataset_tracked.isApprox(T, 1e-14));
}

}  // namespace
}  // namespace kestrel::capture
