// What a renderer is about to hold on the device, checked before any of it is allocated: a scene
// (the raster backend's setScene) or a frame (the compute backend's prepare) whose buffers cannot
// fit in the device's memory is refused with one sentence that says how much it needs (in all,
// and a splat), how much the device has and what to change, and nothing is allocated or
// written. Without the check the same scene failed part-way through its allocations, or not at
// all until the driver or the system ran out. Internal: not installed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/context.h"
#include "engine/resources.h"

namespace psplat {

// One buffer as it will be held: its name in the allocation's own error, its bytes, its use
// (which memory types, so which heaps, VMA can put it in).
struct BufferNeed {
  const char* purpose = "";
  std::uint64_t bytes = 0;
  MemoryUse use = MemoryUse::DeviceOnly;
};

// What the device has for a set of buffers: per heap, VMA's budget (vmaGetHeapBudgets:
// VK_EXT_memory_budget's where the device has it, else VMA's estimate, 80% of the heap's size),
// over the heaps that hold a memory type the buffers' uses allow (host-visible for what the
// host writes or reads, any for the rest); each capped by ctx.deviceMemoryLimit().
struct DeviceMemoryRoom {
  std::uint64_t total = 0;        // the budgets of every heap one of the buffers can use
  std::uint64_t largest[5] = {};  // per MemoryUse: the largest budget of a heap it can use (a buffer lives in one)
  std::uint32_t heaps = 0;        // how many heaps `total` adds up
  bool capped = false;            // the limit, not the heaps, set a number
  std::uint64_t largestFor(MemoryUse use) const { return largest[int(use)]; }
};
DeviceMemoryRoom deviceMemoryRoom(const Context& ctx, const std::vector<BufferNeed>& needs);

// What to say in a refusal, and of what.
struct MemoryRefusal {
  std::string what;    // the subject: "the raster backend's scene"
  std::uint64_t splats = 0;
  std::string splatsWord = "splats";  // "splats", "splats drawn"
  std::string advice;  // the end of the sentence: "draw fewer splats, or ..."
};

// Throws Error (Kind::DeviceMemory, the public API's StatusCode::OutOfDeviceMemory with
// VK_SUCCESS) when `needs` cannot fit: their sum is more than the room's total, or one buffer is
// more than the largest heap it can use. Allocates nothing.
void requireDeviceMemory(const Context& ctx, const std::vector<BufferNeed>& needs, const MemoryRefusal& refusal);

// "1,234,567": a count for a sentence.
std::string withThousands(std::uint64_t n);
// "12.3 MB" (10^6 bytes).
std::string megabytes(std::uint64_t bytes);

}  // namespace psplat
