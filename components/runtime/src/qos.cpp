#include "kestrel/runtime/qos.hpp"

namespace kestrel::runtime {

std::string Qos::describe() const {
  std::string s = reliability == Reliability::Reliable ? "reliable" : "best effort";
  s += ", keep last " + std::to_string(depth);
  s += durability == Durability::TransientLocal ? ", transient local" : ", volatile";
  return s;
}

}  // namespace kestrel::runtime
