#pragma once
// The versions of the rendering libraries this build runs with, read from the libraries
// themselves at run time (what `liondance version` prints; bug reports start here).

#include <string>
#include <utility>
#include <vector>

namespace liondance::render {

// (name, version) pairs: Embree, OpenEXR, OpenImageIO, OpenColorIO, oneTBB.
std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace liondance::render
