#include "engine/commands.h"

#include <chrono>
#include <cstdint>

#include "engine/vk_check.h"

namespace psplat {

UniqueCommandPool createCommandPool(const Context& ctx) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = ctx.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateCommandPool(ctx.device(), &info, ctx.allocationCallbacks(), &pool));
  return UniqueCommandPool(ctx, pool);
}

VkCommandBuffer allocateCommandBuffer(const Context& ctx, VkCommandPool pool) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().AllocateCommandBuffers(ctx.device(), &info, &cmd));
  return cmd;
}

UniqueFence createFence(const Context& ctx, bool signalled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signalled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateFence(ctx.device(), &info, ctx.allocationCallbacks(), &fence));
  return UniqueFence(ctx, fence);
}

void beginOneTimeCommands(const Context& ctx, VkCommandBuffer cmd) {
  PSPLAT_VK_CHECK(ctx.vk().ResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PSPLAT_VK_CHECK(ctx.vk().BeginCommandBuffer(cmd, &begin));
}

void submit(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  info.commandBufferCount = 1;
  info.pCommandBuffers = &cmd;
  PSPLAT_VK_CHECK(ctx.vk().ResetFences(ctx.device(), 1, &fence));
  PSPLAT_VK_CHECK(ctx.vk().QueueSubmit(ctx.queue(), 1, &info, fence));
}

double submitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  const auto start = std::chrono::steady_clock::now();
  submit(ctx, cmd, fence);
  PSPLAT_VK_CHECK(ctx.vk().WaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace psplat
