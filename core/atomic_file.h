// A file written whole or not at all: the contents go to a temporary file beside the target,
// under a name no other writer uses at the same time (the process id and a count within the
// process), which is renamed over the target once it is complete. On any failure the temporary
// file is removed and the target is left as it was. Every output file psplat writes (images,
// stats, plots, error images, cropped figures) goes through it.
#pragma once

#include <functional>
#include <string>

namespace psplat {

// A fresh name for a temporary file in the directory of `path`: ".NAME.tmp.PID.N", hidden.
std::string temporaryPathFor(const std::string& path);

// write(temporary) writes the whole contents to `temporary` and throws on failure; the file is
// then renamed over `path`. What `write` throws is rethrown once the temporary file is removed;
// a failed rename throws Error "<path>: cannot be written (<reason>)".
void writeFileAtomically(const std::string& path, const std::function<void(const std::string& temporary)>& write);

}  // namespace psplat
