// A line of a dataset index (depth.txt, groundtruth.txt, depth.csv, odometry.csv) that was
// skipped, with the counter it goes to and one line naming the file and line number.
#pragma once

#include <string>

namespace kestrel::capture {

struct IndexProblem {
  std::string counter;  // "index_lines_unparsable", "index_lines_out_of_order"
  std::string message;  // "/data/tum/depth.txt:17: cannot parse 'abc' (expected 'timestamp filename')"
};

}  // namespace kestrel::capture
