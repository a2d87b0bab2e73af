// What typed and raw endpoints share (internal): the registry's QoS on Fast DDS endpoint QoS,
// RTPS times in nanoseconds, a reader's matched writers, a writer's matched readers and its wait
// for their acknowledgments.
#pragma once

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/rtps/common/Time_t.h>

#include <cstdint>

#include "kestrel/runtime/qos.hpp"

namespace kestrel::runtime::detail {

inline int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<int64_t>(t.seconds()) * 1000000000LL + static_cast<int64_t>(t.nanosec());
}

template <class EndpointQos>
void apply(const Qos& q, EndpointQos* qos) {
  using namespace eprosima::fastdds::dds;
  qos->reliability().kind =
      q.reliability == Qos::Reliability::Reliable ? RELIABLE_RELIABILITY_QOS : BEST_EFFORT_RELIABILITY_QOS;
  qos->durability().kind =
      q.durability == Qos::Durability::TransientLocal ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  qos->history().kind = KEEP_LAST_HISTORY_QOS;
  qos->history().depth = q.depth;
  // Kestrel's types are unbounded (strings, sequences): samples are sized per write.
  qos->endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos->data_sharing().off();
}

inline int matched_writers(eprosima::fastdds::dds::DataReader* reader) {
  eprosima::fastdds::dds::SubscriptionMatchedStatus s;
  reader->get_subscription_matched_status(s);
  return s.current_count;
}

inline int matched_readers(eprosima::fastdds::dds::DataWriter* writer) {
  eprosima::fastdds::dds::PublicationMatchedStatus s;
  writer->get_publication_matched_status(s);
  return s.current_count;
}

inline bool wait_for_acknowledgments(eprosima::fastdds::dds::DataWriter* writer, double timeout_s) {
  const auto sec = static_cast<int32_t>(timeout_s);
  const auto nsec = static_cast<uint32_t>((timeout_s - sec) * 1e9);
  return writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(sec, nsec)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

}  // namespace kestrel::runtime::detail
