// Reads a text index line by line: skips blank lines and '#' comments, strips '\r', splits on
// whitespace (or on commas for CSV). Private to kestrel_capture.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel::capture {

class LineReader {
 public:
  // Throws std::runtime_error naming the file if it cannot be opened.
  explicit LineReader(const std::string& path, char separator = ' ') : path_(path), separator_(separator), in_(path) {
    if (!in_) throw std::runtime_error(path + ": cannot open");
    const auto slash = path.find_last_of('/');
    name_ = slash == std::string::npos ? path : path.substr(slash + 1);
  }

  // The next data line's fields; false at the end of the file.
  bool next(std::vector<std::string>* fields) {
    while (std::getline(in_, line_)) {
      ++line_number_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      const auto first = line_.find_first_not_of(" \t");
      if (first == std::string::npos || line_[first] == '#') continue;
      split(fields);
      return true;
    }
    return false;
  }

  int line_number() const { return line_number_; }
  const std::string& line() const { return line_; }
  std::string where() const { return name_ + ":" + std::to_string(line_number_); }  // "depth.txt:17"

 private:
  void split(std::vector<std::string>* fields) const {
    fields->clear();
    if (separator_ == ' ') {
      std::size_t i = 0;
      while (i < line_.size()) {
        while (i < line_.size() && (line_[i] == ' ' || line_[i] == '\t')) ++i;
        if (i >= line_.size()) break;
        std::size_t j = i;
        while (j < line_.size() && line_[j] != ' ' && line_[j] != '\t') ++j;
        fields->push_back(line_.substr(i, j - i));
        i = j;
      }
    } else {
      std::size_t i = 0;
      while (true) {
        const std::size_t j = line_.find(separator_, i);
        fields->push_back(line_.substr(i, j == std::string::npos ? std::string::npos : j - i));
        if (j == std::string::npos) break;
        i = j + 1;
      }
    }
  }

  std::string path_;
  std::string name_;
  char separator_;
  std::ifstream in_;
  std::string line_;
  int line_number_ = 0;
};

}  // namespace kestrel::capture
