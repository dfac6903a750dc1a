#pragma once
// The idlc-generated C types of ravon's topics and their topic descriptors, for the typed Topic, Writer
// and Reader templates. The DDS type names are ROS 2's (e.g. "nav_msgs::msg::dds_::Odometry_").
#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped.h"
#include "geometry_msgs/msg/TransformStamped.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "ravon_msgs/msg/TimeHealth.h"
#include "ravon_msgs/msg/VoStatus.h"
#include "std_msgs/msg/Header.h"
#include "tf2_msgs/msg/TFMessage.h"

namespace ravon::drivers::dds {

using TimeMsg = builtin_interfaces_msg_dds__Time_;
using HeaderMsg = std_msgs_msg_dds__Header_;
using PoseWithCovarianceMsg = geometry_msgs_msg_dds__PoseWithCovariance_;
using PoseWithCovarianceStampedMsg = geometry_msgs_msg_dds__PoseWithCovarianceStamped_;
using OdometryMsg = nav_msgs_msg_dds__Odometry_;
using OccupancyGridMsg = nav_msgs_msg_dds__OccupancyGrid_;
using VoStatusMsg = ravon_msgs_msg_dds__VoStatus_;
using TimeHealthMsg = ravon_msgs_msg_dds__TimeHealth_;
using TransformStampedMsg = geometry_msgs_msg_dds__TransformStamped_;
using TfMessageMsg = tf2_msgs_msg_dds__TFMessage_;

template <typename Message>
struct MessageDescriptor;

template <>
struct MessageDescriptor<PoseWithCovarianceStampedMsg> {
  static constexpr const dds_topic_descriptor_t* value =
      &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc;
};
template <>
struct MessageDescriptor<OdometryMsg> {
  static constexpr const dds_topic_descriptor_t* value = &nav_msgs_msg_dds__Odometry__desc;
};
template <>
struct MessageDescriptor<OccupancyGridMsg> {
  static constexpr const dds_topic_descriptor_t* value = &nav_msgs_msg_dds__OccupancyGrid__desc;
};
template <>
struct MessageDescriptor<VoStatusMsg> {
  static constexpr const dds_topic_descriptor_t* value = &ravon_msgs_msg_dds__VoStatus__desc;
};
template <>
struct MessageDescriptor<TimeHealthMsg> {
  static constexpr const dds_topic_descriptor_t* value = &ravon_msgs_msg_dds__TimeHealth__desc;
};

template <>
struct MessageDescriptor<TfMessageMsg> {
  static constexpr const dds_topic_descriptor_t* value = &tf2_msgs_msg_dds__TFMessage__desc;
};

template <typename Message>
concept TopicMessage = requires {
  MessageDescriptor<Message>::value;
};

}  // namespace ravon::drivers::dds
