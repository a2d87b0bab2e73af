#include "kestrel/cli/idl_schema.hpp"

#include <cctype>
#include <stdexcept>

namespace kestrel::idl {
const std::vector<std::pair<std::string_view, std::string_view>>& embedded_sources();
}

namespace kestrel::cli {

int primitive_size(const std::string& n) {
  if (n == "boolean" || n == "octet" || n == "char" || n == "int8" || n == "uint8") return 1;
  if (n == "int16" || n == "uint16" || n == "short" || n == "unsigned short") return 2;
  if (n == "int32" || n == "uint32" || n == "float" || n == "long" || n == "unsigned long") return 4;
  if (n == "int64" || n == "uint64" || n == "double" || n == "long long" || n == "unsigned long long") return 8;
  return 0;
}

namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) {
        if (s[i] == '\n') ++line;
        ++i;
      }
      i += 2;
    } else if (c == '#') {  // preprocessor line: includes are resolved by loading every file
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '"') {
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != '"') ++j;
      out.push_back({std::string(s.substr(i, j + 1 - i)), line});
      i = j + 1;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == '.')) ++j;
      if (j == i) ++j;
      out.push_back({std::string(s.substr(i, j - i)), line});
      i = j;
    } else if (c == ':' && i + 1 < s.size() && s[i + 1] == ':') {
      out.push_back({"::", line});
      i += 2;
    } else {
      out.push_back({std::string(1, c), line});
      ++i;
    }
  }
  return out;
}

class Parser {
 public:
  Parser(std::string_view file, std::vector<Token> tokens, std::map<std::string, StructDef>* out)
      : file_(file), t_(std::move(tokens)), out_(out) {}

  void parse_definitions(const std::string& scope) {
    while (pos_ < t_.size() && peek() != "}") {
      skip_annotations();
      const std::string& w = peek();
      if (w == "module") {
        next();
        std::string name = next();
        expect("{");
        parse_definitions(scope.empty() ? name : scope + "::" + name);
        expect("}");
        expect(";");
      } else if (w == "struct") {
        next();
        parse_struct(scope);
      } else if (w == "const" || w == "typedef" || w == "enum") {
        while (next() != ";") {
        }
      } else {
        fail("unexpected '" + w + "'");
      }
    }
  }

 private:
  void parse_struct(const std::string& scope) {
    StructDef def;
    def.name = scope.empty() ? next() : scope + "::" + next();
    expect("{");
    while (peek() != "}") {
      Field f;
      f.key = skip_annotations();
      f.type = parse_type(scope);
      f.name = next();
      if (peek() == "[") {
        next();
        f.type.array_size = std::stoi(next());
        expect("]");
      }
      expect(";");
      def.fields.push_back(f);
    }
    expect("}");
    expect(";");
    (*out_)[def.name] = def;
  }

  FieldType parse_type(const std::string& scope) {
    FieldType t;
    if (peek() == "sequence") {
      next();
      expect("<");
      t = parse_type(scope);
      if (peek() == ",") {  // bounded sequence: the bound does not change the wire format
        next();
        next();
      }
      expect(">");
      t.sequence = true;
      return t;
    }
    std::string name = next();
    if (name == "unsigned" || (name == "long" && peek() == "long")) {
      while (peek() == "long" || peek() == "short") name += " " + next();
    }
    if (name == "string") {
      t.kind = FieldType::Kind::String;
      t.name = "string";
      if (peek() == "<") {  // bounded string
        next();
        next();
        expect(">");
      }
      return t;
    }
    if (primitive_size(name) > 0) {
      t.kind = FieldType::Kind::Primitive;
      t.name = name;
      return t;
    }
    while (peek() == "::") {
      next();
      name += "::" + next();
    }
    t.kind = FieldType::Kind::Struct;
    t.name = name.find("::") == std::string::npos && !scope.empty() ? scope + "::" + name : name;
    return t;
  }

  // Skips @annotations (with arguments); returns true if one was @key.
  bool skip_annotations() {
    bool key = false;
    while (pos_ < t_.size() && peek() == "@") {
      next();
      std::string name = next();
      if (name == "key" || name == "Key") key = true;
      if (peek() == "(") {
        int depth = 0;
        do {
          std::string w = next();
          if (w == "(") ++depth;
          if (w == ")") --depth;
        } while (depth > 0);
      }
    }
    return key;
  }

  const std::string& peek() {
    static const std::string end;
    return pos_ < t_.size() ? t_[pos_].text : end;
  }
  std::string next() {
    if (pos_ >= t_.size()) fail("unexpected end of file");
    return t_[pos_++].text;
  }
  void expect(const std::string& w) {
    std::string got = next();
    if (got != w) {
      --pos_;
      fail("expected '" + w + "', got '" + got + "'");
    }
  }
  [[noreturn]] void fail(const std::string& what) {
    int line = pos_ < t_.size() ? t_[pos_].line : (t_.empty() ? 0 : t_.back().line);
    throw std::runtime_error(std::string(file_) + ":" + std::to_string(line) + ": " + what);
  }

  std::string_view file_;
  std::vector<Token> t_;
  std::size_t pos_ = 0;
  std::map<std::string, StructDef>* out_;
};

std::string to_scoped(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c == '/') {
      out += "::";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

void Schema::add_idl(std::string_view file_name, std::string_view text) {
  Parser(file_name, tokenize(text), &structs_).parse_definitions("");
}

Schema Schema::embedded() {
  Schema s;
  for (const auto& [file, text] : kestrel::idl::embedded_sources()) s.add_idl(file, text);
  return s;
}

const StructDef* Schema::find(const std::string& name) const {
  auto it = structs_.find(to_scoped(name));
  return it == structs_.end() ? nullptr : &it->second;
}

}  // namespace kestrel::cli
