// The Vulkan Memory Allocator as the engine uses it: VMA 3.0.1 (third_party/vma, pinned, MIT),
// calling Vulkan through the functions psplat loaded (vk_dispatch.h), never through prototypes.
// Internal: not installed (the header itself is, as psplat/third_party/vk_mem_alloc.h, for
// hosts that own a VmaAllocator).
#pragma once

#include <vulkan/vulkan.h>

#ifndef VMA_STATIC_VULKAN_FUNCTIONS
#define VMA_STATIC_VULKAN_FUNCTIONS 0
#endif
#ifndef VMA_DYNAMIC_VULKAN_FUNCTIONS
#define VMA_DYNAMIC_VULKAN_FUNCTIONS 1
#endif
#include "third_party/vma/vk_mem_alloc.h"
