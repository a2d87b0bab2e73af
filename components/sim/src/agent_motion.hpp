// Internal: the motion models as generators of trajectory pieces. Each generator produces its
// motion in fixed chunks (fixed in time, not chosen by queries), so the trajectory depends only
// on the spec and its seed.
#pragma once

#include <memory>
#include <vector>

#include "kestrel/sim/agents.hpp"

namespace kestrel::sim {

class Agent::Generator {
 public:
  virtual ~Generator() = default;
  // Appends the pieces of the next chunk; returns the time up to which motion is now known.
  virtual double extend(std::vector<Piece>* out) = 0;
  int fallbacks = 0;  // random acceleration: segments left unaccelerated
};

std::unique_ptr<Agent::Generator> make_generator(const AgentSpec& spec, const AgentArena& arena);

}  // namespace kestrel::sim
