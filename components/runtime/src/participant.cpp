#include "participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "raw_type.hpp"
#include "type_support.hpp"

namespace kestrel::runtime::detail {

using namespace eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string prefix_string(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream os;
  os << prefix;
  return os.str();
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

// The XML file for a profile name ("shm", "udp") or a path given directly.
std::string profile_path(const NodeOptions& o) {
  namespace fs = std::filesystem;
  if (o.dds_profile.find('/') != std::string::npos ||
      (o.dds_profile.size() > 4 && o.dds_profile.compare(o.dds_profile.size() - 4, 4, ".xml") == 0)) {
    return o.dds_profile;
  }
  return (fs::path(o.config_dir) / "dds" / (o.dds_profile + ".xml")).string();
}

}  // namespace

class Participant::Listener : public DomainParticipantListener {
 public:
  // What a recorder's participant announces (NodeOptions::properties of `kestrel record`).
  struct Recorder {
    std::string id;
    std::map<std::string, int> readers;  // profile -> readers it has there
    bool local = false;                  // its name ends with /kestrel_local
  };

  void on_participant_discovery(DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    auto key = prefix_string(info.info.m_guid.guidPrefix);
    auto& p = participants[key];
    p.guid_prefix = key;
    p.name = info.info.m_participantName.to_string();
    const std::string readers_prefix = kRecorderReadersProperty;
    for (auto it = info.info.m_properties.begin(); it != info.info.m_properties.end(); ++it) {
      const std::string name = it->first();
      if (name == "kestrel.component") p.component = it->second();
      if (name == "kestrel.host") p.host = it->second();
      if (name == "kestrel.pid") p.pid = it->second();
      if (name == kRecorderProperty) recorders[key].id = it->second();
      if (name.rfind(readers_prefix, 0) == 0) {
        recorders[key].readers[name.substr(readers_prefix.size())] = std::atoi(it->second().c_str());
      }
    }
    if (recorders.count(key)) {
      const std::string suffix = "/kestrel_local";
      recorders[key].local = p.name.size() > suffix.size() && p.name.compare(p.name.size() - suffix.size(), suffix.size(), suffix) == 0;
    }
    p.alive = info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
              info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT;
  }
  void on_publisher_discovery(DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    record(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), true,
           info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }
  void on_subscriber_discovery(DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    record(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), false,
           info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }

  void record(const rtps::GUID_t& guid, const std::string& topic, const std::string& type, bool writer, bool alive) {
    std::lock_guard<std::mutex> lock(mutex);
    std::ostringstream os;
    os << guid;
    auto& e = endpoints[os.str()];
    e.topic = topic;
    e.type = type;
    e.writer = writer;
    e.participant_guid_prefix = prefix_string(guid.guidPrefix);
    e.alive = alive;
  }

  // True when, for every recorder seen, a participant of this profile of it is known with all the
  // readers it announced for this profile (and at least one recorder has been seen).
  bool recorders_known(const std::string& profile) const {
    std::lock_guard<std::mutex> lock(mutex);
    std::map<std::string, bool> satisfied;  // recorder id -> all its readers of this profile are known
    for (const auto& [guid, r] : recorders) {
      if (r.id.empty()) continue;
      satisfied.emplace(r.id, false);
      auto want = r.readers.find(profile);
      if (want == r.readers.end() || want->second <= 0) {  // no readers of this profile to wait for
        satisfied[r.id] = true;
        continue;
      }
      if (r.local != (profile == "kestrel_local")) continue;
      int known = 0;
      for (const auto& [g, e] : endpoints) known += (!e.writer && e.alive && e.participant_guid_prefix == guid) ? 1 : 0;
      if (known >= want->second) satisfied[r.id] = true;
    }
    if (satisfied.empty()) return false;
    for (const auto& [id, ok] : satisfied) {
      if (!ok) return false;
    }
    return true;
  }

  mutable std::mutex mutex;
  std::map<std::string, DiscoveredParticipant> participants;
  std::map<std::string, DiscoveredEndpoint> endpoints;
  std::map<std::string, Recorder> recorders;  // by participant guid prefix
};

namespace {
std::string load_profiles(const NodeOptions& o) {
  auto* factory = DomainParticipantFactory::get_instance();
  const std::string path = profile_path(o);
  if (!std::filesystem::exists(path)) {
    throw StartupError("DDS profile '" + o.dds_profile + "': " + path + " does not exist");
  }
  if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw StartupError("DDS profile " + path + ": Fast DDS could not load it (not a valid profile file)");
  }
  return path;
}
}  // namespace

bool Participant::profile_exists(const NodeOptions& o, const std::string& profile) {
  load_profiles(o);
  DomainParticipantQos qos;
  return DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(profile, qos) ==
         ReturnCode_t::RETCODE_OK;
}

Participant::Participant(const NodeOptions& o, const std::string& profile) : vehicle_(o.vehicle), profile_(profile) {
  auto* factory = DomainParticipantFactory::get_instance();
  const std::string path = load_profiles(o);
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw StartupError("DDS profile " + path + ": no participant profile named '" + profile + "'");
  }
  qos.name("kestrel/" + o.vehicle + "/" + o.instance + (profile == "kestrel" ? "" : "/" + profile));
  auto& props = qos.properties().properties();
  props.emplace_back("kestrel.component", o.component, true);
  props.emplace_back("kestrel.host", host_name(), true);
  props.emplace_back("kestrel.pid", std::to_string(getpid()), true);
  for (const auto& [k, v] : o.properties) props.emplace_back(k, v, true);

  if (o.track_discovery || o.wait_for_recorder_s > 0) listener_ = std::make_unique<Listener>();
  participant_ = factory->create_participant(o.domain_id, qos, listener_.get(), StatusMask::none());
  if (participant_ == nullptr) {
    throw StartupError("cannot create a DDS participant on domain " + std::to_string(o.domain_id) +
                       " with profile " + path);
  }
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) throw StartupError("cannot create DDS publisher/subscriber");
  if (o.wait_for_recorder_s > 0 && !wait_for_recorders(o.wait_for_recorder_s)) {
    spdlog::warn("participant {}: no recorder's readers known after {} s (KESTREL_WAIT_FOR_RECORDER); going on, its "
                 "first samples may be missing from the recording", qos.name().to_string(), o.wait_for_recorder_s);
  }
}

bool Participant::wait_for_recorders(double timeout_s) const {
  if (!listener_) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!listener_->recorders_known(profile_)) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

TypeSupport Participant::type(const TopicInfo& info, bool raw) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = types_.find(info.dds_type_name);
  if (it != types_.end()) {
    if (raw_[info.dds_type_name] != raw) {
      throw std::runtime_error("type " + info.dds_type_name + " is already used " + (raw ? "typed" : "raw") +
                               " on this participant: a " + (raw ? "raw" : "typed") +
                               " endpoint for it needs a node of its own");
    }
    return it->second;
  }
  TypeSupport ts = raw ? TypeSupport(new RawType(info.dds_type_name)) : make_type_support(info.dds_type_name);
  if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + info.dds_type_name);
  }
  types_.emplace(info.dds_type_name, ts);
  raw_[info.dds_type_name] = raw;
  return ts;
}

eprosima::fastdds::dds::Topic* Participant::topic(const TopicInfo& info, bool raw) {
  type(info, raw);
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string name = wire_name(vehicle_, info.name);
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  eprosima::fastdds::dds::Topic* t = participant_->create_topic(name, info.dds_type_name, TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("cannot create topic " + name);
  topics_.emplace(name, t);
  return t;
}

std::vector<DiscoveredEndpoint> Participant::endpoints() const {
  std::vector<DiscoveredEndpoint> out;
  if (!listener_) return out;
  std::lock_guard<std::mutex> lock(listener_->mutex);
  for (const auto& kv : listener_->endpoints) out.push_back(kv.second);
  return out;
}

std::vector<DiscoveredParticipant> Participant::participants() const {
  std::vector<DiscoveredParticipant> out;
  if (!listener_) return out;
  std::lock_guard<std::mutex> lock(listener_->mutex);
  for (const auto& kv : listener_->participants) out.push_back(kv.second);
  return out;
}

}  // namespace kestrel::runtime::detail
