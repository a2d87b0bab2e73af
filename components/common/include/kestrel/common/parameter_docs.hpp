// The shipped parameter file and the README's parameter table, rendered from a component's
// declarations (parameters.hpp), so neither can drift from the code: `kestrel-<name>
// --print-params yaml|markdown` prints them, `tools/params-sync` writes them into config/ and the
// component's README, and the `params_docs` test fails when a committed copy differs.
#pragma once

#include <string>

#include "kestrel/common/parameters.hpp"

namespace kestrel {

// config/<component>.yaml: the title and notes as a comment, one map per section, every key with
// its default and a comment "meaning, unit; range …". Throws std::logic_error when the
// declarations reopen a map already closed (keys of one section must be declared together).
std::string render_parameters_yaml(const ParameterDocs& docs);

// A Markdown table (key, default, unit, range, meaning; a row per section) and the rules checked
// across keys, as the component README's "Parameters" section carries it between the markers
// below.
std::string render_parameters_markdown(const ParameterDocs& docs);

inline constexpr const char* kParametersBeginMarker = "<!-- parameters: generated from the code by tools/params-sync; do not edit -->";
inline constexpr const char* kParametersEndMarker = "<!-- parameters: end -->";

}  // namespace kestrel
