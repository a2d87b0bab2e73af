// A Fast DDS type whose samples are CDR bytes (internal): serialize / deserialize copy the payload,
// the name, size and key come from the registered type it stands for, so its endpoints match the
// typed ones. Keys (system/health's component name) are computed by decoding the bytes with the
// generated type, which only keyed topics pay for.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace kestrel::runtime::detail {

struct RawData {
  std::vector<uint8_t> cdr;
};

class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawType(const std::string& dds_type_name);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;

 private:
  eprosima::fastdds::dds::TypeSupport typed_;  // the generated type: name, size, key
};

}  // namespace kestrel::runtime::detail
