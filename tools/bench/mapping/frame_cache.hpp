// Stores generated benchmark frames in a file so repeated runs skip the ray casting (private
// to the benchmark). The file starts with the generating parameters; a mismatch means "regenerate".
#pragma once

#include <string>
#include <vector>

#include "synthetic_scene.hpp"

namespace kestrel::bench {

bool load_frames(const std::string& path, const std::string& tag, std::vector<Frame>* frames);
bool save_frames(const std::string& path, const std::string& tag, const std::vector<Frame>& frames);

}  // namespace kestrel::bench
