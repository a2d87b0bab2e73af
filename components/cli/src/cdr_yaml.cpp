#include "kestrel/cli/cdr_yaml.hpp"

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace kestrel::cli {

namespace {

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& bytes) : b_(bytes) {
    if (b_.size() < 4) throw CdrError("sample shorter than its encapsulation header");
    // Encapsulation: 0x00 0x00 CDR big endian, 0x00 0x01 CDR little endian.
    little_ = (b_[1] & 1) != 0;
    pos_ = 4;
  }

  void align(std::size_t n) {
    std::size_t rel = pos_ - 4;
    if (rel % n) pos_ += n - rel % n;
  }

  template <class T>
  T read() {
    align(sizeof(T));
    need(sizeof(T));
    uint8_t tmp[sizeof(T)];
    std::memcpy(tmp, b_.data() + pos_, sizeof(T));
    if (!little_) std::reverse(tmp, tmp + sizeof(T));
    T v;
    std::memcpy(&v, tmp, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  std::string read_string() {
    uint32_t n = read<uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n > 0 ? n - 1 : 0);  // n counts the NUL
    pos_ += n;
    return s;
  }

  void need(std::size_t n) const {
    if (pos_ + n > b_.size()) {
      throw CdrError("sample ends at byte " + std::to_string(b_.size()) + ", needed " + std::to_string(pos_ + n));
    }
  }

 private:
  const std::vector<uint8_t>& b_;
  std::size_t pos_;
  bool little_ = true;
};

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

class Printer {
 public:
  Printer(const Schema& schema, Reader& r, const YamlOptions& o) : schema_(schema), r_(r), o_(o) {}

  void print_struct(const StructDef& def, int indent, std::ostream& os) {
    for (const auto& f : def.fields) {
      os << std::string(indent, ' ') << f.name << ":";
      print_field(f.type, indent, os);
    }
  }

 private:
  void print_field(const FieldType& t, int indent, std::ostream& os) {
    if (t.sequence || t.array_size > 0) {
      std::size_t n = t.sequence ? r_.read<uint32_t>() : static_cast<std::size_t>(t.array_size);
      if (t.kind == FieldType::Kind::Struct) {
        if (n == 0) os << " []";
        os << "\n";
        const StructDef* def = lookup(t.name);
        for (std::size_t i = 0; i < n; ++i) {
          std::ostringstream item;
          print_struct(*def, indent + 4, item);
          std::string text = item.str();
          // "- " replaces the first indentation of the item's first line.
          os << std::string(indent + 2, ' ') << "- " << text.substr(static_cast<std::size_t>(indent + 4));
        }
        return;
      }
      os << " [";
      std::size_t shown = n;
      if (n > o_.max_array_items) shown = t.name == "uint8" || t.name == "int8" || t.name == "octet" ? 0 : 8;
      for (std::size_t i = 0; i < n; ++i) {
        std::string v = scalar(t);
        if (i < shown) os << (i ? ", " : "") << v;
      }
      if (shown < n) os << (shown ? ", ..." : "...");
      os << "]";
      if (shown < n) os << "  # " << n << (t.name == "uint8" || t.name == "int8" ? " bytes" : " elements");
      os << "\n";
      return;
    }
    if (t.kind == FieldType::Kind::Struct) {
      os << "\n";
      print_struct(*lookup(t.name), indent + 2, os);
      return;
    }
    os << " " << scalar(t) << "\n";
  }

  std::string scalar(const FieldType& t) {
    if (t.kind == FieldType::Kind::String) return quote(r_.read_string());
    const std::string& n = t.name;
    std::ostringstream os;
    if (n == "boolean") return r_.read<uint8_t>() ? "true" : "false";
    if (n == "uint8" || n == "octet" || n == "char") return std::to_string(r_.read<uint8_t>());
    if (n == "int8") return std::to_string(r_.read<int8_t>());
    if (n == "int16" || n == "short") return std::to_string(r_.read<int16_t>());
    if (n == "uint16" || n == "unsigned short") return std::to_string(r_.read<uint16_t>());
    if (n == "int32" || n == "long") return std::to_string(r_.read<int32_t>());
    if (n == "uint32" || n == "unsigned long") return std::to_string(r_.read<uint32_t>());
    if (n == "int64" || n == "long long") return std::to_string(r_.read<int64_t>());
    if (n == "uint64" || n == "unsigned long long") return std::to_string(r_.read<uint64_t>());
    if (n == "float") {
      os << std::setprecision(7) << r_.read<float>();
      return os.str();
    }
    if (n == "double") {
      os << std::setprecision(15) << r_.read<double>();
      return os.str();
    }
    throw CdrError("unsupported primitive type " + n);
  }

  const StructDef* lookup(const std::string& name) {
    const StructDef* def = schema_.find(name);
    if (def == nullptr) throw CdrError("no schema for type " + name);
    return def;
  }

  const Schema& schema_;
  Reader& r_;
  const YamlOptions& o_;
};

}  // namespace

std::string cdr_to_yaml(const Schema& schema, const std::string& type_name, const std::vector<uint8_t>& cdr,
                        const YamlOptions& options) {
  const StructDef* def = schema.find(type_name);
  if (def == nullptr) throw CdrError("no schema for type " + type_name);
  Reader r(cdr);
  Printer p(schema, r, options);
  std::ostringstream os;
  p.print_struct(*def, 0, os);
  return os.str();
}

}  // namespace kestrel::cli
