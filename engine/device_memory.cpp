#include "engine/device_memory.h"

#include <algorithm>
#include <cstdio>

#include "engine/vma.h"
#include "model/error.h"

namespace psplat {
namespace {

// The memory properties VMA requires of a buffer of `use` (resources.cpp's allocation flags):
// mapped memory for what the host writes or reads; anything for the rest (an upload buffer
// where the host cannot write goes through a staging copy, which is its own BufferNeed).
VkMemoryPropertyFlags requiredFlags(MemoryUse use) {
  switch (use) {
    case MemoryUse::HostWrite:
    case MemoryUse::Staging:
    case MemoryUse::Readback: return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
    default: return 0;
  }
}

}  // namespace

std::string withThousands(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string megabytes(std::uint64_t bytes) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.1f MB", double(bytes) * 1e-6);
  return text;
}

DeviceMemoryRoom deviceMemoryRoom(const Context& ctx, const std::vector<BufferNeed>& needs) {
  const VkPhysicalDeviceMemoryProperties& memory = ctx.memoryProperties();
  VmaBudget budgets[VK_MAX_MEMORY_HEAPS]{};
  vmaGetHeapBudgets(ctx.allocator(), budgets);
  const std::uint64_t limit = ctx.deviceMemoryLimit();
  DeviceMemoryRoom room;
  bool used[VK_MAX_MEMORY_HEAPS] = {};
  for (const BufferNeed& need : needs) {
    const VkMemoryPropertyFlags required = requiredFlags(need.use);
    for (std::uint32_t t = 0; t < memory.memoryTypeCount; ++t) {
      const VkMemoryPropertyFlags flags = memory.memoryTypes[t].propertyFlags;
      // VMA puts no buffer of psplat's in protected or lazily allocated memory.
      if ((flags & required) != required ||
          (flags & (VK_MEMORY_PROPERTY_PROTECTED_BIT | VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT)))
        continue;
      const std::uint32_t heap = memory.memoryTypes[t].heapIndex;
      used[heap] = true;
      std::uint64_t& largest = room.largest[int(need.use)];
      largest = std::max<std::uint64_t>(largest, budgets[heap].budget);
    }
  }
  for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h)
    if (used[h]) {
      room.total += budgets[h].budget;
      ++room.heaps;
    }
  if (limit) {
    room.capped = room.total > limit;
    room.total = std::min(room.total, limit);
    for (std::uint64_t& largest : room.largest) {
      room.capped = room.capped || largest > limit;
      largest = std::min(largest, limit);
    }
  }
  return room;
}

void requireDeviceMemory(const Context& ctx, const std::vector<BufferNeed>& needs, const MemoryRefusal& refusal) {
  std::uint64_t total = 0;
  for (const BufferNeed& need : needs) total += need.bytes;
  const DeviceMemoryRoom room = deviceMemoryRoom(ctx, needs);
  const BufferNeed* tooLarge = nullptr;  // one buffer no heap it can use can hold
  for (const BufferNeed& need : needs)
    if (need.bytes > room.largestFor(need.use) && (!tooLarge || need.bytes > tooLarge->bytes)) tooLarge = &need;
  if (total <= room.total && !tooLarge) return;

  std::string parts;
  for (const BufferNeed& need : needs) {
    if (need.bytes == 0 || need.bytes * 100 < total) continue;  // the parts that matter: 1% and more
    parts += (parts.empty() ? "" : ", ") + std::string(need.purpose) + " " + megabytes(need.bytes);
  }
  std::string sentence = refusal.what + " needs " + megabytes(total) + " of device memory";
  if (refusal.splats) {
    char perSplat[32];
    std::snprintf(perSplat, sizeof(perSplat), "%.1f", double(total) / double(refusal.splats));
    sentence += ", " + std::string(perSplat) + " bytes a splat for its " + withThousands(refusal.splats) + " " +
                refusal.splatsWord;
  }
  sentence += " (" + parts + "), and device \"" + ctx.deviceName() + "\" has ";
  const std::string heaps = room.heaps == 1 ? "the budget of its memory heap" : "the budgets of its memory heaps";
  const std::string source = ctx.memoryBudget() ? " (VK_EXT_memory_budget)" : " (VMA's estimate, 80% of the heap size)";
  if (total > room.total) {
    sentence += megabytes(room.total) + " for them: " + heaps + source;
  } else {
    sentence += "room for them in all, but the " + std::string(tooLarge->purpose) + " alone needs " +
                megabytes(tooLarge->bytes) + " and the largest memory heap it can use has " +
                megabytes(room.largestFor(tooLarge->use)) + source;
  }
  if (room.capped)
    sentence += ", capped at " + megabytes(ctx.deviceMemoryLimit()) + " by " + ctx.deviceMemoryLimitSource();
  sentence += "; " + refusal.advice;
  throw Error(sentence, Error::Kind::DeviceMemory);
}

}  // namespace psplat
