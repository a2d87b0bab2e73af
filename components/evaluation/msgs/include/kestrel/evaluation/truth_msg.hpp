// kestrel_msgs/SimTruth -> evaluation::TruthSample, for the judges that read sim/truth from DDS
// (kestrel-mission, the integration tests' judges and truth-fed stand-ins). Includes generated
// message headers (Fast CDR only, no Fast DDS). Stateless, thread safe.
#pragma once

#include "kestrel/evaluation/truth_track.hpp"
#include "kestrel_msgs/msg/SimTruth.h"

namespace kestrel::evaluation {

TruthSample from_msg(const kestrel_msgs::msg::SimTruth& m);

}  // namespace kestrel::evaluation
