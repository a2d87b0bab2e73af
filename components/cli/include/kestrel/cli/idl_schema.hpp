// The message schemas, parsed from the IDL files embedded at build time, so the CLI can
// print any registered type field by field. Understands the IDL subset Kestrel's (and
// ROS 2's) message files use: modules, structs, constants, sequence<T>, fixed arrays, string,
// the integer/float/boolean types and annotations such as @key (kept) and @default (ignored).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel::cli {

struct FieldType {
  enum class Kind { Primitive, String, Struct };
  Kind kind = Kind::Primitive;
  std::string name;     // "uint32", "string", or a struct's full name "std_msgs::msg::Header"
  bool sequence = false;
  int array_size = 0;   // > 0 for T name[N]
};

struct Field {
  std::string name;
  FieldType type;
  bool key = false;
};

struct StructDef {
  std::string name;  // "sensor_msgs::msg::Image"
  std::vector<Field> fields;
};

class Schema {
 public:
  // Parses IDL text; throws std::runtime_error with the file and line of a syntax error.
  void add_idl(std::string_view file_name, std::string_view text);
  // Every IDL file compiled into the binary (idl/**.idl).
  static Schema embedded();
  // By full name "sensor_msgs::msg::Image" or ROS name "sensor_msgs/msg/Image"; nullptr if unknown.
  const StructDef* find(const std::string& name) const;
  std::size_t size() const { return structs_.size(); }

 private:
  std::map<std::string, StructDef> structs_;
};

// Size in bytes of a primitive ("float64" style aliases included); 0 if not a primitive.
int primitive_size(const std::string& name);

}  // namespace kestrel::cli
