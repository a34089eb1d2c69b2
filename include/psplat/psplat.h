// psplat's API for a Vulkan host: the one header a host engine includes.
//
//   #include <psplat/psplat.h>
//
// - The host's loader: psplat calls Vulkan only through the PFN_vkGetInstanceProcAddr the host
//   passes (its loader's, volk's, or a table of its own); the engine does not link libvulkan.
//   This header needs only Vulkan's types: include it after volk.h, or with VK_NO_PROTOTYPES.
// - The host's allocator: psplat's buffers come from the host's VmaAllocator when it passes one
//   (VMA 3.x, the release psplat was built with: psplat/third_party/vk_mem_alloc.h), else from
//   one psplat makes on the host's device; the host's VkAllocationCallbacks are honoured.
// - No exceptions: every call returns a Status (or a Result<T>) with one sentence; nothing
//   leaves these calls by throwing, so a host compiled with -fno-exceptions links and runs.
// - Movable handles (Engine, Renderer) over implementations the header does not show.
// docs/embedding.md walks through a host frame by frame; examples/host and examples/volk_host
// are two complete hosts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan_core.h>

#include <psplat/scene.h>
#include <psplat/settings.h>

typedef struct VmaAllocator_T* VmaAllocator;  // the Vulkan Memory Allocator's handle

namespace psplat {

struct ApiAccess;  // psplat's own code: the internals behind a handle

inline constexpr int kVersionMajor = 0, kVersionMinor = 2, kVersionPatch = 0;

// ---------------------------------------------------------------------------------------------
// Status and Result

enum class StatusCode : std::uint32_t {
  Ok = 0,
  InvalidArgument,   // a bad value from the caller: the message names the field and the value
  Unsupported,       // the device, the format or the call order cannot do what was asked
  OutOfHostMemory,
  OutOfDeviceMemory, // an allocation failed (vkResult() says so), or a scene or frame was refused
                     // before any allocation: it needs more device memory than the device has
  VulkanError,       // a Vulkan call failed: vkResult() says which result, the message which call
};

class Status {
 public:
  Status() = default;  // Ok
  Status(StatusCode code, std::string message, VkResult vkResult = VK_SUCCESS)
      : code_(code), vkResult_(vkResult), message_(std::move(message)) {}
  bool ok() const { return code_ == StatusCode::Ok; }
  explicit operator bool() const { return ok(); }
  StatusCode code() const { return code_; }
  VkResult vkResult() const { return vkResult_; }  // VK_SUCCESS unless a Vulkan call failed
  const std::string& message() const { return message_; }  // one sentence; empty when ok

 private:
  StatusCode code_ = StatusCode::Ok;
  VkResult vkResult_ = VK_SUCCESS;
  std::string message_;
};

// A value or the Status that says why there is none.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}
  Result(Status status) : status_(std::move(status)) {}
  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }
  // Only when ok(): the value.
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() & { return *value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

// ---------------------------------------------------------------------------------------------
// What a device needs, as data a host merges into its own device selection

struct DeviceRequirements {
  std::uint32_t apiVersion = VK_API_VERSION_1_3;  // instance and device
  VkQueueFlags queueFlags = VK_QUEUE_GRAPHICS_BIT;
  // The features psplat enables: largePoints; dynamicRendering and synchronization2 (1.3).
  VkPhysicalDeviceFeatures features{};
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  std::vector<const char*> requiredDeviceExtensions;  // none today
  // Used where the host enables them (HostDevice says which): VK_EXT_memory_budget, and
  // VK_EXT_rasterization_order_attachment_access with its colour feature (the raster backend's
  // layers).
  std::vector<const char*> optionalDeviceExtensions;
  std::uint32_t minPushConstantsSize = 0;  // bytes of push constants the pipelines use
  float minPointSizeMax = 1.0f;            // pointSizeRange[1] at least this (wider splats go as quads)

  // Turn on psplat's features in the host's own chain: `features` (sType FEATURES_2) and
  // `vulkan13` (sType VULKAN_1_3_FEATURES, which the host links into features.pNext itself).
  void mergeInto(VkPhysicalDeviceFeatures2& features, VkPhysicalDeviceVulkan13Features& vulkan13) const;
};
DeviceRequirements deviceRequirements();

// Whether `physicalDevice` meets deviceRequirements(): Ok, or Unsupported with one sentence
// naming everything it lacks. `getInstanceProcAddr` as for HostDevice.
Status checkPhysicalDevice(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance,
                           VkPhysicalDevice physicalDevice);

// ---------------------------------------------------------------------------------------------
// Engine: psplat on one device

// The host's objects; psplat destroys none of them. The device was created with
// deviceRequirements() merged in, and `queueFamily` has graphics. psplat submits nothing to
// `queue` (it records into the host's command buffers); the queue is for hosts that ask psplat
// to, and for the family.
struct HostDevice {
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;  // the host's loader
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queueFamily = 0;
  VmaAllocator allocator = nullptr;  // the host's VMA allocator; null: psplat makes its own
  const VkAllocationCallbacks* allocationCallbacks = nullptr;  // host memory for Vulkan objects
  bool memoryBudgetEnabled = false;  // the host enabled VK_EXT_memory_budget on `device`
  // The host enabled VK_EXT_rasterization_order_attachment_access on `device` with its
  // rasterizationOrderColorAttachmentAccess feature: the raster backend can then draw the depth,
  // normal and id layers (RenderSettings::layers); without it they are refused, and the compute
  // backend draws them.
  bool rasterOrderAttachmentsEnabled = false;
};

// psplat's own instance and device (headless programs, tests, the viewer): the system loader
// (libvulkan.so.1, opened at run time), a real GPU if present, else lavapipe.
struct HeadlessOptions {
  std::string deviceName;   // case-insensitive substring of the device's name; empty: the best
  bool validation = false;  // VK_LAYER_KHRONOS_validation, its messages recorded
};

// Device memory allocated through the allocator psplat uses (with psplat's own allocator: psplat's
// alone; with the host's: the host's too), and the heaps' budgets (VK_EXT_memory_budget where
// enabled, else VMA's estimate: 80% of each heap).
struct MemoryReport {
  std::uint64_t deviceLocalBytes = 0;  // in DEVICE_LOCAL memory types
  std::uint64_t hostVisibleBytes = 0;  // in HOST_VISIBLE memory types (a resizable BAR is both)
  std::uint64_t budgetBytes = 0, usageBytes = 0;  // all heaps, the whole process
  bool budgetFromExtension = false;
};

class Engine {
 public:
  static Result<Engine> create(const HostDevice& host);
  static Result<Engine> createHeadless(const HeadlessOptions& options);
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;
  ~Engine();  // destroys only psplat's own objects; waits for nothing (see Renderer::~Renderer)

  // The Vulkan objects this engine draws on: the host's (create) or psplat's own (createHeadless),
  // with the vkGetInstanceProcAddr they are called through, for a headless program that records
  // and submits its own commands. allocator is the VmaAllocator psplat allocates with.
  HostDevice handles() const;
  std::string deviceName() const;
  bool deviceLocalIsHostVisible() const;  // lavapipe, integrated GPUs, a resizable BAR
  MemoryReport memory() const;
  // Validation messages (warnings and errors) recorded so far (createHeadless with validation).
  std::vector<std::string> validationMessages() const;

  struct Impl;
  Impl* impl() const { return impl_.get(); }

 private:
  friend struct ApiAccess;
  explicit Engine(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------
// The host's camera

// The host's matrices as it draws its own geometry with them:
//   view        world -> the host's eye space; a rigid transform
//   projection  eye -> Vulkan clip space (x right, y down the framebuffer, z the depth value): a
//               perspective with square pixels (glm::perspectiveRH_ZO or _NO with [1][1]
//               negated for Vulkan's y), reverse-Z and infinite-far variants, and off-centre
//               ones: a temporal anti-aliasing jitter (translate(2 jx / W, 2 jy / H, 0) * P, jx
//               and jy in pixels) or an asymmetric frustum (glm::frustumRH_ZO, left != -right),
//               whose [2][0] and [2][1] move the principal point. Orthographic projections,
//               skew, non-square pixels and mirrored views are refused with a sentence
//   extent      the target's size in pixels, the viewport the host draws with
struct HostView {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  VkExtent2D extent{0, 0};
};

// ---------------------------------------------------------------------------------------------
// Rendering

// What a renderer draws into, fixed for its lifetime.
struct RendererOptions {
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // COLOR_ATTACHMENT and COLOR_ATTACHMENT_BLEND
  // Raster only. UNDEFINED: no depth attachment. Otherwise a depth format the splats test
  // against with depthCompare and never write (GREATER_OR_EQUAL for reverse-Z).
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  std::uint32_t framesInFlight = 2;  // the host's frame slots, 1 to 8
  bool forceStaging = false;  // upload through a staging copy even where memory is host-visible (a test seam)
  Backend backend = Backend::Raster;
};

// Where record() draws: a colour image of the renderer's format and the prepared extent, in
// COLOR_ATTACHMENT_OPTIMAL before and after (its writes done at COLOR_ATTACHMENT_OUTPUT for the
// raster backend, at COPY for the compute backend, whose image needs TRANSFER_DST usage too).
struct FrameTarget {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkExtent2D extent{0, 0};
  VkImageView depth = VK_NULL_HANDLE;  // raster with a depth format: DEPTH(_STENCIL)_ATTACHMENT_OPTIMAL
  // Raster: clear to transparent black first, or draw over what the image holds. The compute
  // backend writes every pixel (true is required).
  bool clear = true;
};

// One interface for both backends (RendererOptions::backend).
//
// Splats live on the device: setScene() uploads them once, and a frame re-sorts and writes only
// its draw order (4 bytes a splat, none when the view is unchanged). Edits in place are told
// with update(); an edit not told is not drawn (the device keeps the old splats) until
// update() or setScene(), though the CPU sort sees it when the view next changes.
//
// Frames in flight: beginFrame(i) with the host's frame index says the host has waited for the
// fence of its last submission in slot i; psplat then reuses and frees only what slot i used.
// Nothing in psplat waits on the device, the destructor included: destroy a renderer once the
// host knows its submissions have completed (after its fences, or vkDeviceWaitIdle).
class Renderer {
 public:
  static Result<Renderer> create(Engine& engine, const RendererOptions& options);
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  // The scene to draw, kept by reference (it must outlive its use; the renderer reads its splats
  // at setScene/update and its positions at each re-sort). Its splats and shapes are uploaded
  // in the next recorded frame.
  Status setScene(const Scene& scene);
  // Splats [first, first + count) of the scene were edited in place (any field, and shapes);
  // they are uploaded in the next recorded frame, and the next frame re-sorts.
  Status update(std::size_t first, std::size_t count);
  Status updateAll();

  // Compile every pipeline `settings` can need, outside any command buffer.
  Status warmUp(const RenderSettings& settings);
  Status beginFrame(std::uint32_t frameIndex);
  // CPU work for one frame: with the host's camera, or with the scene's own camera and image
  // size (headless programs).
  Result<FrameStats> prepare(const HostView& view, const RenderSettings& settings);
  Result<FrameStats> prepare(const RenderSettings& settings);

  // Record the frame into `target`: uploads, then (raster) rendering begun and ended by psplat,
  // or (compute) the tile pass and its copy. Outside any rendering the host has begun.
  Status record(VkCommandBuffer cmd, const FrameTarget& target);
  // For a host that draws splats inside its own rendering (raster only): recordUpload outside
  // it, then recordDraws inside rendering on a target of the renderer's formats.
  Status recordUpload(VkCommandBuffer cmd);
  Status recordDraws(VkCommandBuffer cmd);
  // For such a host, a frame prepared with RenderSettings::layers (raster): the layers pass,
  // outside any rendering, after the rendering recordDraws drew in (record() does it itself).
  Status recordLayers(VkCommandBuffer cmd);
  // After record() (and recordLayers), for a frame prepared with RenderSettings::layers and the
  // host's view: each pixel's expected depth Z as the host's depth value, its projection of
  // view-space depth Z, written into `depth` (a view of a `depthFormat` image of the frame's
  // extent, in DEPTH_ATTACHMENT_OPTIMAL, or DEPTH_STENCIL_ATTACHMENT_OPTIMAL with stencil, kept),
  // at every pixel: the far plane's value (1; 0 for reverse-Z) where no splat is drawn. Outside
  // any rendering; both backends (docs/embedding.md, "Depth for the host").
  Status recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat);
  // After the frame's fence: counters only the device knows (FrameStats::skippedEvaluations).
  Status collectFrameStats(FrameStats& stats) const;
  // After the frame's fence, for a frame prepared with RenderSettings::layers: its depth, normal
  // and id layers (PixelLayers), read from the device's memory. Both backends; the raster backend's
  // come from a pass record() records after the colour (recordLayers for a host's own rendering).
  Result<PixelLayers> readLayers() const;

  const RendererOptions& options() const;

  struct Impl;
  Impl* impl() const { return impl_.get(); }

 private:
  friend struct ApiAccess;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace psplat
