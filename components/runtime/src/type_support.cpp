// The one translation unit that includes every generated PubSubTypes header.
#include "type_support.hpp"

#include <functional>
#include <map>
#include <stdexcept>

#include "kestrel_all_pubsub_types.h"

namespace kestrel::runtime::detail {

eprosima::fastdds::dds::TypeSupport make_type_support(const std::string& dds_type_name) {
  using Factory = std::function<eprosima::fastdds::dds::TopicDataType*()>;
  static const std::map<std::string, Factory> factories = {
#define KESTREL_TYPE(pkg, Name) {#pkg "::msg::dds_::" #Name "_", [] { return new pkg::msg::Name##PubSubType(); }},
#include "kestrel/runtime/types.def"
#undef KESTREL_TYPE
  };
  auto it = factories.find(dds_type_name);
  if (it == factories.end()) throw std::invalid_argument("unknown message type " + dds_type_name);
  return eprosima::fastdds::dds::TypeSupport(it->second());
}

}  // namespace kestrel::runtime::detail
