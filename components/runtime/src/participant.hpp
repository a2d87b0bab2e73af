// One Fast DDS participant per process, with its publisher, subscriber and topics. Internal.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kestrel/runtime/discovery.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::runtime::detail {

class Participant {
 public:
  // profile: the participant profile in the DDS profile file: "kestrel" (every topic), or
  // "kestrel_local" (host-local topics). Throws StartupError.
  Participant(const NodeOptions& options, const std::string& profile);
  // True if the node's DDS profile file defines the participant profile.
  static bool profile_exists(const NodeOptions& options, const std::string& profile);
  ~Participant();

  eprosima::fastdds::dds::DomainParticipant* dds() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  // The topic on the wire (rt/<vehicle>/<name>), its type registered on first use: the generated
  // type, or with raw the CDR-bytes type of raw_endpoint.hpp (one of the two per type name).
  eprosima::fastdds::dds::Topic* topic(const TopicInfo& info, bool raw = false);
  eprosima::fastdds::dds::TypeSupport type(const TopicInfo& info, bool raw = false);
  const std::string& vehicle() const { return vehicle_; }

  std::vector<DiscoveredEndpoint> endpoints() const;
  std::vector<DiscoveredParticipant> participants() const;
  // Waits until this participant knows every reader that each recorder announces for its profile
  // (NodeOptions::wait_for_recorder_s); false after timeout_s without that.
  bool wait_for_recorders(double timeout_s) const;

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::TypeSupport> types_;
  std::map<std::string, bool> raw_;  // type name -> registered as the raw type
  std::string vehicle_;
  std::string profile_;
};

}  // namespace kestrel::runtime::detail
