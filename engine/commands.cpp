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
  PSPLAT_VK_CHECK(vkCreateCommandPool(ctx.device(), &info, nullptr, &pool));
  return UniqueCommandPool(ctx.device(), pool);
}

VkCommandBuffer allocateCommandBuffer(const Context& ctx, VkCommandPool pool) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &info, &cmd));
  return cmd;
}

UniqueFence createFence(const Context& ctx, bool signalled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signalled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateFence(ctx.device(), &info, nullptr, &fence));
  return UniqueFence(ctx.device(), fence);
}

void beginOneTimeCommands(VkCommandBuffer cmd) {
  PSPLAT_VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
}

void submit(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  info.commandBufferCount = 1;
  info.pCommandBuffers = &cmd;
  PSPLAT_VK_CHECK(vkResetFences(ctx.device(), 1, &fence));
  PSPLAT_VK_CHECK(vkQueueSubmit(ctx.queue(), 1, &info, fence));
}

double submitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  const auto start = std::chrono::steady_clock::now();
  submit(ctx, cmd, fence);
  PSPLAT_VK_CHECK(vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace psplat
