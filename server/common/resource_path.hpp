#pragma once
// Where armd finds the files it ships with (the arm config, scenarios, the built page). Installed,
// they sit beside the program's own bin/ directory (/opt/armd/bin/armd → /opt/armd/config); run
// from a build tree, they are in the source checkout that build was configured from.

#include <filesystem>

namespace armd {

// The installed copy, prefix/`installed` where the running program is prefix/bin/NAME, if that
// exists; otherwise `in_source`, the path inside the checkout.
std::filesystem::path resource_path(const std::filesystem::path& installed, const std::filesystem::path& in_source);

}  // namespace armd
