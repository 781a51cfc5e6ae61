// Writing run outputs: result.json and friends, atomically (temp file + rename), so a
// killed run never leaves a half-written file behind.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sim {

// Writes `text` to `path` through a temporary file in the same folder and a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

void writeJsonAtomically(const std::string& path, const nlohmann::json& value);

}  // namespace sim
