// VMA's implementation, compiled once into libpsplat_engine.a, alone in this object file: a
// host that compiles VMA's implementation itself (to pass psplat its own VmaAllocator) links
// its own copy, and the linker then leaves this object out.
#define VMA_IMPLEMENTATION
#include "engine/vma.h"
