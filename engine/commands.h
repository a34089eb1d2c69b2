// Command pools, command buffers and fences for a program that submits its own work (the
// application's headless targets and viewer, the tests' stand-in host). psplat's renderers only
// record into a command buffer they are given; these are the submitting side's few steps.
#pragma once

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/vk_object.h"

namespace psplat {

// A pool on the context's queue family whose command buffers can be reset one by one.
UniqueCommandPool createCommandPool(const Context& ctx);
// One primary command buffer from `pool` (freed with the pool).
VkCommandBuffer allocateCommandBuffer(const Context& ctx, VkCommandPool pool);
UniqueFence createFence(const Context& ctx, bool signalled = false);

// Reset `cmd` and begin it for one submission.
void beginOneTimeCommands(const Context& ctx, VkCommandBuffer cmd);
// Submit `cmd` (recorded and ended) alone with `fence`, reset first, without waiting.
void submit(const Context& ctx, VkCommandBuffer cmd, VkFence fence);
// The same, then wait for the fence: milliseconds from the submit to the fence.
double submitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence);

}  // namespace psplat
