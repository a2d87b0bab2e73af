// Fast DDS type support for every registered message type (types.def). Internal.
#pragma once

#include <fastdds/dds/topic/TypeSupport.hpp>

#include <string>

namespace kestrel::runtime::detail {

// A new TypeSupport for the DDS type name; throws std::invalid_argument if unknown.
eprosima::fastdds::dds::TypeSupport make_type_support(const std::string& dds_type_name);

}  // namespace kestrel::runtime::detail
