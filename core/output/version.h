#pragma once
// Phosphor's version and the versions of the libraries it was built with and
// runs against, for --version and for the metadata of every image.

#include <string>

namespace phosphor {

const char* version();
// One line per library: "Embree 3.13.5", "OpenImageIO 2.4.7", ...
std::string dependencyVersions();

}  // namespace phosphor
