#include "engine/device_workarounds.h"

namespace psplat {

std::uint32_t llvmpipeVectorBits(std::string_view name) {
  constexpr std::string_view prefix = "llvmpipe", suffix = " bits)";
  if (name.substr(0, prefix.size()) != prefix || name.size() < suffix.size() ||
      name.substr(name.size() - suffix.size()) != suffix)
    return 0;
  const std::size_t end = name.size() - suffix.size();
  std::size_t start = end;
  while (start > 0 && name[start - 1] >= '0' && name[start - 1] <= '9') --start;
  // The width stands after ", " (lavapipe: "(LLVM 15.0.6, 256 bits)"), as 1 to 5 digits.
  if (start == end || end - start > 5 || start < 2 || name.substr(start - 2, 2) != ", ") return 0;
  std::uint32_t bits = 0;
  for (std::size_t i = start; i < end; ++i) bits = bits * 10 + std::uint32_t(name[i] - '0');
  return bits;
}

std::vector<std::string> rasterWorkarounds(std::string_view deviceName) {
  if (llvmpipeVectorBits(deviceName) != 0) return {kLavapipeVectorWidthWorkaround};
  return {};
}

}  // namespace psplat
