#include "core/atomic_file.h"

#include <atomic>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "model/error.h"

namespace psplat {
namespace fs = std::filesystem;

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned long> count{0};
  const fs::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                           std::to_string(count.fetch_add(1));
  return (p.parent_path() / name).string();
}

void writeFileAtomically(const std::string& path, const std::function<void(const std::string& temporary)>& write) {
  const std::string temporary = temporaryPathFor(path);
  std::error_code ec;
  try {
    write(temporary);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    throw Error(path + ": cannot be written (" + reason + ")");
  }
}

}  // namespace psplat
