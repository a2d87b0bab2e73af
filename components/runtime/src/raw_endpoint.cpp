// Raw (CDR bytes) DataReader / DataWriter on registry topics.
#include "kestrel/runtime/raw_endpoint.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <spdlog/spdlog.h>

#include <cstring>
#include <map>
#include <mutex>

#include "endpoint_qos.hpp"
#include "kestrel/runtime/node.hpp"
#include "participant.hpp"
#include "raw_type.hpp"
#include "type_support.hpp"

namespace kestrel::runtime {

using namespace eprosima::fastdds::dds;

class RawReader : public DataReaderListener {
 public:
  RawReader(Node& node, const TopicInfo& info, RawCallback cb, RawReaderOptions options)
      : info_(info), callback_(std::move(cb)) {
    auto& p = node.participant_for(info);
    type_ = p.type(info, true);
    Qos q = info.qos;
    if (options.depth > 0) q.depth = options.depth;
    DataReaderQos qos = DATAREADER_QOS_DEFAULT;
    detail::apply(q, &qos);
    subscriber_ = p.subscriber();
    reader_ = subscriber_->create_datareader(p.topic(info, true), qos, this, StatusMask::data_available());
    if (reader_ == nullptr) throw std::runtime_error("cannot create a raw reader for " + info.name);
  }
  ~RawReader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }

  void on_data_available(DataReader* reader) override {
    SampleInfo si;
    detail::RawData data;
    while (reader->take_next_sample(&data, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data) continue;  // dispose / unregister notifications carry no sample
      SampleMeta meta;
      meta.source_stamp_ns = detail::to_ns(si.source_timestamp);
      meta.reception_stamp_ns = detail::to_ns(si.reception_timestamp);
      meta.serialized_bytes = static_cast<uint32_t>(data.cdr.size());
      try {
        callback_(std::move(data.cdr), meta);
      } catch (const std::exception& e) {
        spdlog::error("raw callback on {} threw: {}", info_.name, e.what());
      }
      data.cdr = {};
    }
  }

  int matched() const { return detail::matched_writers(reader_); }

 private:
  TopicInfo info_;
  RawCallback callback_;
  TypeSupport type_;
  DataReader* reader_ = nullptr;
  Subscriber* subscriber_ = nullptr;
};

class RawWriter {
 public:
  RawWriter(Node& node, const TopicInfo& info, const Qos& q) : info_(info) {
    auto& p = node.participant_for(info);
    DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
    Qos with_key = q;
    with_key.keyed = info.qos.keyed;
    detail::apply(with_key, &qos);
    publisher_ = p.publisher();
    writer_ = publisher_->create_datawriter(p.topic(info, true), qos);
    if (writer_ == nullptr) throw std::runtime_error("cannot create a raw writer for " + info.name);
  }
  ~RawWriter() { publisher_->delete_datawriter(writer_); }

  bool write(const uint8_t* cdr, std::size_t size) {
    sample_.cdr.assign(cdr, cdr + size);
    return writer_->write(&sample_);
  }
  int matched() const { return detail::matched_readers(writer_); }
  bool wait_for_acknowledgments(double timeout_s) { return detail::wait_for_acknowledgments(writer_, timeout_s); }

 private:
  TopicInfo info_;
  DataWriter* writer_ = nullptr;
  Publisher* publisher_ = nullptr;
  detail::RawData sample_;
};

std::shared_ptr<RawReader> make_raw_reader(Node& node, const TopicInfo& topic, RawCallback on_sample,
                                           RawReaderOptions options) {
  return std::make_shared<RawReader>(node, topic, std::move(on_sample), options);
}
int matched_writers(const RawReader& reader) { return reader.matched(); }

std::shared_ptr<RawWriter> make_raw_writer(Node& node, const TopicInfo& topic, const Qos& qos) {
  return std::make_shared<RawWriter>(node, topic, qos);
}
bool write_raw(RawWriter& writer, const uint8_t* cdr, std::size_t size) { return writer.write(cdr, size); }
int matched_readers(const RawWriter& writer) { return writer.matched(); }
bool wait_for_acknowledgments(RawWriter& writer, double timeout_s) { return writer.wait_for_acknowledgments(timeout_s); }

bool decodes(const TopicInfo& topic, const uint8_t* cdr, std::size_t size) {
  static std::mutex mutex;
  static std::map<std::string, TypeSupport> types;
  TypeSupport ts;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = types.find(topic.dds_type_name);
    if (it == types.end()) it = types.emplace(topic.dds_type_name, detail::make_type_support(topic.dds_type_name)).first;
    ts = it->second;
  }
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  std::memcpy(payload.data, cdr, size);
  payload.length = static_cast<uint32_t>(size);
  void* sample = ts.create_data();
  bool ok = false;
  try {
    ok = size >= 4 && ts.deserialize(&payload, sample);
  } catch (...) {
    ok = false;  // Fast CDR throws when a length runs past the end
  }
  ts.delete_data(sample);
  return ok;
}

}  // namespace kestrel::runtime
