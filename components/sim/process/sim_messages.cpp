#include "sim_messages.hpp"


#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/depth_image.hpp"

namespace kestrel::sim {

using runtime::to_point;
using runtime::to_time_msg;
using runtime::to_vector3;

void fill_depth_image(const DepthFrame& frame, int64_t stamp_ns, sensor_msgs::msg::Image* msg) {
  runtime::fill_depth_image(frame.depth_mm, frame.width, frame.height, stamp_ns, kCameraFrame, msg);
}

sensor_msgs::msg::CameraInfo make_camera_info(const PinholeCamera& c, int64_t stamp_ns) {
  return runtime::make_camera_info(c, stamp_ns, kCameraFrame, "plumb_bob", {0.0, 0.0, 0.0, 0.0, 0.0});
}

void fill_truth(const World& world, const TruthSample& s, double vehicle_radius_m, const std::string& scenario,
                kestrel_msgs::msg::SimTruth* msg) {
  msg->header().stamp(to_time_msg(s.stamp_ns));
  msg->header().frame_id(kWorldFrame);
  msg->scenario(scenario);
  msg->seed(world.seed());
  msg->sim_time_s(s.t_s);
  msg->agents_time_s(s.agents_t_s);
  msg->agents_moving(s.agents_moving);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = s.q_world_body.toRotationMatrix();
  T.translation() = s.position_m;
  msg->vehicle_pose(runtime::to_pose(T));
  msg->vehicle_velocity(to_vector3(s.velocity_mps));
  msg->vehicle_acceleration(to_vector3(s.acceleration_mps2));
  msg->vehicle_radius_m(static_cast<float>(vehicle_radius_m));
  msg->armed(s.armed);
  auto states = world.agent_states(s.agents_t_s);
  msg->agents().clear();
  msg->agents().reserve(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    kestrel_msgs::msg::AgentTruth a;
    a.id(static_cast<uint32_t>(i));
    a.shape(states[i].shape == AgentShape::kCylinder ? kestrel_msgs::msg::AgentTruth_Constants::SHAPE_CYLINDER
                                                          : kestrel_msgs::msg::AgentTruth_Constants::SHAPE_ELLIPSOID);
    a.position(to_point(states[i].position));
    a.velocity(to_vector3(s.agents_moving ? states[i].velocity : Eigen::Vector3d::Zero()));
    a.semi_axes(to_vector3(states[i].semi_axes));
    msg->agents().push_back(a);
  }
  msg->clearance_m(s.clearance_m);
  msg->min_clearance_m(s.min_clearance_m);
  msg->in_collision(s.in_collision);
  msg->collisions(s.collisions);
  msg->goal(to_point(world.goal()));
  msg->goal_reached(s.goal_reached);
}

void fill_true_obstacles(const World& world, const TruthSample& s, uint32_t frame_index,
                         kestrel_msgs::msg::ObstacleArray* msg) {
  msg->header().stamp(to_time_msg(s.stamp_ns));
  msg->header().frame_id(kWorldFrame);
  msg->frame_index(frame_index);
  auto states = world.agent_states(s.agents_t_s);
  msg->obstacles().clear();
  msg->obstacles().reserve(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    // A cylinder as the smallest ellipsoid containing it, as the planner would get it.
    const MovingEllipsoid e = states[i].moving_ellipsoid(0.0);
    kestrel_msgs::msg::Obstacle o;
    o.id(static_cast<uint32_t>(i));
    o.classification(kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC);
    o.class_final(true);
    o.lost(false);
    o.position(to_point(e.position));
    o.velocity(to_vector3(s.agents_moving ? e.velocity : Eigen::Vector3d::Zero()));
    o.semi_axes(to_vector3(e.semi_axes));
    o.inflation_m(0.0f);
    o.orientation(runtime::to_quaternion(Eigen::Quaterniond(e.rotation)));
    o.age_s(s.agents_t_s);
    o.point_count(0);
    msg->obstacles().push_back(o);
  }
}

}  // namespace kestrel::sim
