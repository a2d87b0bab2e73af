#include "kestrel/common/parameter_docs.hpp"

#include <stdexcept>
#include <vector>

namespace kestrel {
namespace {

// The comment column of the YAML file.
constexpr std::size_t kCommentColumn = 33;

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

std::string with_comment(std::string line, const std::string& comment) {
  if (comment.empty()) return line;
  if (line.size() + 1 < kCommentColumn) line.resize(kCommentColumn - 1, ' ');
  else line += ' ';
  return line + "# " + comment;
}

std::string parameter_comment(const ParameterDoc& e) {
  std::string c = e.meaning;
  if (!e.unit.empty()) c += (c.empty() ? "" : ", ") + e.unit;
  if (!e.range.empty()) c += (e.type == "one of" ? "; one of " : "; range ") + e.range;
  return c;
}

// Opens the maps of `path` below those already open (open: the current nesting); throws when a
// map closed earlier would have to be reopened.
void open_maps(const std::vector<std::string>& path, const std::string& comment_of_last,
               std::vector<std::string>* open, std::vector<std::string>* closed, std::string* out) {
  std::size_t common = 0;
  while (common < open->size() && common < path.size() && (*open)[common] == path[common]) ++common;
  for (std::size_t i = open->size(); i > common; --i) {
    std::string full;
    for (std::size_t j = 0; j < i; ++j) full += (j ? "." : "") + (*open)[j];
    closed->push_back(full);
  }
  open->resize(common);
  for (std::size_t i = common; i < path.size(); ++i) {
    std::string full;
    for (std::size_t j = 0; j <= i; ++j) full += (j ? "." : "") + path[j];
    for (const auto& c : *closed)
      if (c == full) throw std::logic_error("parameters: the keys of '" + full + "' are not declared together");
    if (i == 0 && !out->empty()) *out += "\n";
    const std::string line = std::string(2 * i, ' ') + path[i] + ":";
    *out += with_comment(line, i + 1 == path.size() ? comment_of_last : "") + "\n";
    open->push_back(path[i]);
  }
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string render_parameters_yaml(const ParameterDocs& docs) {
  std::string head;
  if (!docs.title.empty()) head += "# " + docs.title + "\n";
  for (const auto& n : docs.notes) head += n.empty() ? "#\n" : "# " + n + "\n";
  head += "# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys\n"
          "# are refused, and each comment is the key's meaning, unit and accepted range.\n";
  std::string body;
  std::vector<std::string> open, closed;
  for (const auto& e : docs.entries) {
    std::vector<std::string> path = split(e.key);
    if (e.is_section) {
      open_maps(path, e.meaning, &open, &closed, &body);
      continue;
    }
    const std::string leaf = path.back();
    path.pop_back();
    const bool was_in_a_map = !open.empty();
    open_maps(path, "", &open, &closed, &body);
    if (path.empty() && was_in_a_map) body += "\n";  // a top-level key after a map, set apart as a section
    const std::string line = std::string(2 * path.size(), ' ') + leaf + ": " + e.default_yaml;
    body += with_comment(line, parameter_comment(e)) + "\n";
  }
  return head + "\n" + body;
}

std::string render_parameters_markdown(const ParameterDocs& docs) {
  std::string out = std::string(kParametersBeginMarker) + "\n\n";
  out += "`config/" + docs.component + ".yaml`; every key is required, unknown keys are refused.\n\n";
  out += "| key | default | unit | range | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& e : docs.entries) {
    if (e.is_section) {
      out += "| **`" + e.key + "`** | | | | " + cell(e.meaning) + " |\n";
      continue;
    }
    const std::string range = e.type == "one of" ? "one of " + e.range : e.range;
    out += "| `" + e.key + "` | `" + cell(e.default_yaml) + "` | " + cell(e.unit) + " | " + cell(range) + " | " +
           cell(e.meaning) + " |\n";
  }
  if (!docs.rules.empty()) {
    out += "\nChecked across keys at start-up:\n\n";
    for (const auto& r : docs.rules) out += "- `" + r.key + "` " + cell(r.text) + "\n";
  }
  return out + "\n" + kParametersEndMarker + "\n";
}

}  // namespace kestrel
