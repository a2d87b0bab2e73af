#include "raw_type.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

#include "type_support.hpp"

namespace kestrel::runtime::detail {

using eprosima::fastrtps::rtps::SerializedPayload_t;

RawType::RawType(const std::string& dds_type_name) : typed_(make_type_support(dds_type_name)) {
  setName(typed_->getName());
  m_typeSize = typed_->m_typeSize;
  m_isGetKeyDefined = typed_->m_isGetKeyDefined;
  // The generated types announce no type object; neither does this one, so matching is by name.
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawType::serialize(void* data, SerializedPayload_t* payload) {
  const auto& cdr = static_cast<RawData*>(data)->cdr;
  if (cdr.size() < 4 || cdr.size() > payload->max_size) return false;
  std::memcpy(payload->data, cdr.data(), cdr.size());
  payload->length = static_cast<uint32_t>(cdr.size());
  // The encapsulation's second byte: 0x01 little endian (CDR_LE), 0x00 big endian (CDR_BE).
  payload->encapsulation = (cdr[1] & 1) != 0 ? CDR_LE : CDR_BE;
  return true;
}

bool RawType::deserialize(SerializedPayload_t* payload, void* data) {
  auto& cdr = static_cast<RawData*>(data)->cdr;
  cdr.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<uint32_t>(static_cast<RawData*>(data)->cdr.size()); };
}

void* RawType::createData() { return new RawData(); }

void RawType::deleteData(void* data) { delete static_cast<RawData*>(data); }

bool RawType::getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) {
  if (!m_isGetKeyDefined) return false;
  const auto& cdr = static_cast<RawData*>(data)->cdr;
  SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<uint32_t>(cdr.size());
  void* sample = typed_.create_data();
  bool ok = false;
  try {
    ok = typed_.deserialize(&payload, sample) && typed_.get_key(sample, handle, force_md5);
  } catch (...) {
    ok = false;  // bytes that do not decode have no key
  }
  typed_.delete_data(sample);
  return ok;
}

}  // namespace kestrel::runtime::detail
