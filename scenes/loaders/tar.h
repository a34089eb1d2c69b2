// tar archives as InVesalius projects hold them: ustar and GNU headers (512-byte blocks, octal or
// base-256 numbers), GNU long names ('L') and pax extended headers ('x': path and size). Regular
// files are kept; directories, links and the rest are skipped. Internal to psplat's loaders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace psplat::loaders::detail {

struct TarEntry {
  std::string name;
  std::size_t offset = 0;  // of the data, in the archive
  std::size_t size = 0;
};

// Regular files by name (a later entry of the same name replaces an earlier one, as extracting
// would), names without leading "./". `wasGzip` only words the message for data that is no tar
// archive; errors name `origin`.
std::map<std::string, TarEntry> readTar(const std::uint8_t* data, std::size_t size, bool wasGzip,
                                        const std::string& origin);

// `name` without its leading "./" (any number of them), as readTar stores names.
std::string withoutDotSlash(std::string name);

}  // namespace psplat::loaders::detail
