// Type-erased DataWriter / DataReader on registry topics.
#include "kestrel/runtime/endpoint.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <spdlog/spdlog.h>

#include "endpoint_qos.hpp"
#include "kestrel/runtime/node.hpp"
#include "participant.hpp"
#include "type_support.hpp"

namespace kestrel::runtime::detail {

using namespace eprosima::fastdds::dds;

class Writer {
 public:
  Writer(Node& node, const TopicInfo& info) : info_(info) {
    auto& p = node.participant_for(info);
    DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
    apply(info.qos, &qos);
    writer_ = p.publisher()->create_datawriter(p.topic(info), qos);
    if (writer_ == nullptr) throw std::runtime_error("cannot create a writer for " + info.name);
    counters_ = node.health().add_topic(info.name, true);
    health_ = &node.health();
    publisher_ = p.publisher();
  }
  ~Writer() { publisher_->delete_datawriter(writer_); }

  bool write(const void* sample) {
    bool ok = writer_->write(const_cast<void*>(sample));
    health_->topic_event(*counters_, !ok);
    return ok;
  }
  int matched() const { return detail::matched_readers(writer_); }
  bool wait_for_acknowledgments(double timeout_s) { return detail::wait_for_acknowledgments(writer_, timeout_s); }

 private:
  TopicInfo info_;
  DataWriter* writer_ = nullptr;
  Publisher* publisher_ = nullptr;
  Health* health_ = nullptr;
  std::shared_ptr<TopicCounters> counters_;
};

class Reader : public DataReaderListener {
 public:
  Reader(Node& node, const TopicInfo& info, SampleCallback cb, ReaderOptions options)
      : info_(info), callback_(std::move(cb)), options_(options) {
    auto& p = node.participant_for(info);
    type_ = p.type(info);
    DataReaderQos qos = DATAREADER_QOS_DEFAULT;
    apply(info.qos, &qos);
    subscriber_ = p.subscriber();
    reader_ = subscriber_->create_datareader(p.topic(info), qos, this, StatusMask::data_available());
    if (reader_ == nullptr) throw std::runtime_error("cannot create a reader for " + info.name);
  }
  ~Reader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }

  void on_data_available(DataReader* reader) override {
    SampleInfo si;
    while (true) {
      void* raw = type_.create_data();
      if (reader->take_next_sample(raw, &si) != ReturnCode_t::RETCODE_OK) {
        type_.delete_data(raw);
        return;
      }
      if (!si.valid_data) {  // dispose / unregister notifications carry no sample
        type_.delete_data(raw);
        continue;
      }
      TypeSupport ts = type_;
      std::shared_ptr<void> sample(raw, [ts](void* d) mutable { ts.delete_data(d); });
      SampleMeta meta;
      meta.source_stamp_ns = to_ns(si.source_timestamp);
      meta.reception_stamp_ns = to_ns(si.reception_timestamp);
      if (options_.measure_size) meta.serialized_bytes = type_->getSerializedSizeProvider(raw)();
      try {
        callback_(std::move(sample), meta);
      } catch (const std::exception& e) {
        spdlog::error("callback on {} threw: {}", info_.name, e.what());
      }
    }
  }

  int matched() const { return detail::matched_writers(reader_); }

 private:
  TopicInfo info_;
  SampleCallback callback_;
  ReaderOptions options_;
  TypeSupport type_;
  DataReader* reader_ = nullptr;
  Subscriber* subscriber_ = nullptr;
};

std::shared_ptr<Writer> make_writer(Node& node, const TopicInfo& topic) {
  return std::make_shared<Writer>(node, topic);
}
bool write(Writer& writer, const void* sample) { return writer.write(sample); }
int matched_readers(const Writer& writer) { return writer.matched(); }
bool wait_for_acknowledgments(Writer& writer, double timeout_s) { return writer.wait_for_acknowledgments(timeout_s); }

std::shared_ptr<Reader> make_reader(Node& node, const TopicInfo& topic, SampleCallback on_sample,
                                    ReaderOptions options) {
  return std::make_shared<Reader>(node, topic, std::move(on_sample), options);
}
int matched_writers(const Reader& reader) { return reader.matched(); }

std::vector<uint8_t> serialize(const TopicInfo& topic, const void* sample) {
  TypeSupport ts = make_type_support(topic.dds_type_name);
  uint32_t size = ts->getSerializedSizeProvider(const_cast<void*>(sample))();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!ts.serialize(const_cast<void*>(sample), &payload)) return {};
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

std::string generated_type_name(const std::string& dds_type_name) {
  return make_type_support(dds_type_name).get_type_name();
}

std::shared_ptr<void> deserialize(const TopicInfo& topic, const std::vector<uint8_t>& cdr) {
  TypeSupport ts = make_type_support(topic.dds_type_name);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<uint32_t>(cdr.size());
  void* raw = ts.create_data();
  bool ok = false;
  try {
    ok = ts.deserialize(&payload, raw);
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    ts.delete_data(raw);
    return nullptr;
  }
  return std::shared_ptr<void>(raw, [ts](void* d) mutable { ts.delete_data(d); });
}

}  // namespace kestrel::runtime::detail
