// The volk host's own Vulkan: volk as its loader, an instance (the Khronos validation layer and
// a messenger when PSPLAT_VALIDATION=1), a device with psplat's requirements merged into the
// host's own feature chain, its VMA allocator, images and buffers from that allocator, and the
// mesh pipeline. Compiled with -fno-exceptions: every call returns false after printing one
// sentence to stderr.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>
#include <volk.h>

#include <psplat/third_party/vk_mem_alloc.h>

namespace gpu {

// True for VK_SUCCESS; otherwise prints "`what` failed with VkResult N" and returns false.
bool ok(VkResult result, const char* what);

// The validation layer's warnings and errors so far (each printed to stderr as it comes).
int validationMessages();

struct Device {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t family = 0;
  bool memoryBudget = false;  // VK_EXT_memory_budget enabled (psplat's optional extension)
  VmaAllocator allocator = nullptr;

  // volk, the instance, the first device psplat accepts (named like PSPLAT_DEVICE if set), the
  // device and the allocator.
  bool create();
  void destroy();
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VmaAllocation allocation = nullptr;
  VkImageView view = VK_NULL_HANDLE;
};
bool createImage(const Device& d, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                 Image& image);
void destroy(const Device& d, Image& image);

// A mapped buffer the host writes (vertices) or reads (the frame).
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VmaAllocation allocation = nullptr;
  void* mapped = nullptr;
};
bool createMappedBuffer(const Device& d, VkDeviceSize size, VkBufferUsageFlags usage, bool hostReads, Buffer& buffer);
void destroy(const Device& d, Buffer& buffer);

struct Vertex {
  glm::vec3 position, color;
};

// The opaque mesh: examples/host's shaders, depth test LESS with depth writes.
struct MeshPipeline {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
bool createMeshPipeline(const Device& d, VkFormat colorFormat, VkFormat depthFormat, MeshPipeline& pipeline);
void destroy(const Device& d, MeshPipeline& pipeline);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

}  // namespace gpu
