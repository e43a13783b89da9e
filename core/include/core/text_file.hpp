#pragma once
// Whole-file reads for the project's text inputs (scene files, tools.toml,
// motion scripts). Callers word their own error message.
#include <filesystem>
#include <optional>
#include <string>

namespace ts {

// The file's bytes, or nothing when it cannot be opened or read.
std::optional<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace ts
