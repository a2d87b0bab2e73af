// kestrel-perception's conversions between the wire messages and kestrel_perception's plain
// structs (components/perception/README.md, "Process"), field for field. Conversions from the
// wire check what a malformed message can get wrong and say why instead of throwing;
// conversions to the wire cannot fail. Stamps travel as integer nanoseconds so that an output's
// header.stamp is the depth image's stamp exactly (a double of seconds since 1970 holds only
// ~0.2 µs).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/pose_buffer.hpp"
#include "kestrel/perception/types.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::perception::msgs {

inline constexpr const char* kWorldFrame = "world";

// "" if the image can be read as 16-bit little-endian depth in millimetres (encoding 16UC1 or
// mono16, is_bigendian 0, an even step), else why not. Its size against the camera and its
// buffer length are the library's checks (FrameStatus::kImageSizeMismatch).
std::string depth_encoding_problem(const sensor_msgs::msg::Image& image);

// The intrinsics of a CameraInfo (K: fx = k[0], fy = k[4], cx = k[2], cy = k[5]; the image is
// rectified, so distortion is ignored), or nullopt with *why set when they are not usable:
// zero or huge size, non-finite or non-positive focal lengths, non-finite principal point.
std::optional<PinholeCamera> to_camera(const sensor_msgs::msg::CameraInfo& info, std::string* why);

// T_world_body at the message's stamp. Not validated here: the pose buffer rejects and counts
// non-finite poses and bad quaternions (PerceptionHealth::odometry_invalid).
StampedPose to_pose(const nav_msgs::msg::Odometry& odometry);

// The farthest (Euclidean) a back-projected sample of this camera can lie from the optical
// centre when its depth is at most max_depth_m: the ray through the farthest image corner.
// kestrel-map treats a scan point farther than the scan's max_range_m as a miss (it clears
// space up to max_range_m and marks nothing), while the library cuts samples by depth (optical
// z), so the scan carries this range: every point perception sends is a return.
double max_ray_length_m(const PinholeCamera& camera, double max_depth_m);

// Cloud fields x, y, z FLOAT32 then class UINT8 (Scan_Constants), point_step 13, height 1,
// little endian, frame "world"; header.stamp = stamp_ns; max_range_m as given.
void to_msg(const Scan& scan, std::int64_t stamp_ns, double max_range_m, kestrel_msgs::msg::Scan* msg);
// Every field of every obstacle; covariances row-major; footprint stamps from their seconds.
void to_msg(const ObstacleArray& obstacles, std::int64_t stamp_ns, kestrel_msgs::msg::ObstacleArray* msg);

}  // namespace kestrel::perception::msgs
