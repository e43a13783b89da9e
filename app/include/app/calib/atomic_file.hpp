#pragma once
// Writes a whole file or nothing: the text goes to "<path>.tmp-<pid>" and is
// renamed over `path` only once it is complete.
#include <filesystem>
#include <string_view>

#include "core/result.hpp"

namespace ts::calib {

Status writeFileAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace ts::calib
