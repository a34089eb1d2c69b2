// The host example's own Vulkan, through libvulkan and its prototypes as a host engine has it:
// an instance (with the Khronos validation layer and a messenger when PSPLAT_VALIDATION=1), a
// device with psplat's requirements merged into the host's features, images, buffers and the
// opaque mesh pipeline. Nothing of psplat's here but psplat::deviceRequirements() and
// psplat::checkPhysicalDevice(). Errors are the host's own exceptions (std::runtime_error).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace host {

// Throws std::runtime_error naming `what` unless `result` is VK_SUCCESS.
void check(VkResult result, const char* what);

// The validation layer's warnings and errors so far (each printed to stderr as it comes).
int validationMessages();

struct Device {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t family = 0;

  // The first device psplat accepts (checkPhysicalDevice), named like PSPLAT_DEVICE if set.
  Device();
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};
Image createImage(const Device& d, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, VkImageAspectFlags aspect);
void destroy(const Device& d, Image& image);

// A host-visible, coherent, mapped buffer.
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
};
Buffer createHostBuffer(const Device& d, VkDeviceSize size, VkBufferUsageFlags usage);
void destroy(const Device& d, Buffer& buffer);

struct Vertex {
  glm::vec3 position, color;
};

// The host's opaque pass: its mesh shaders (mesh.vert, mesh.frag; the view-projection matrix a
// vertex push constant), depth test LESS with depth writes, viewport and scissor dynamic.
struct MeshPipeline {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
MeshPipeline createMeshPipeline(const Device& d, VkFormat colorFormat, VkFormat depthFormat);
void destroy(const Device& d, MeshPipeline& pipeline);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

// Copy `image` (COLOR_ATTACHMENT_OPTIMAL, written as a colour attachment) into `buffer` and
// make the copy visible to the host; the image is left in TRANSFER_SRC_OPTIMAL.
void recordReadback(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer);

}  // namespace host
