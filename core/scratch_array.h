// Working storage kept between frames by code that prepares every frame: uninitialised, it
// grows and never shrinks, and large arrays ask for transparent huge pages.
#pragma once

#include <cstddef>
#include <new>
#include <utility>

namespace psplat {

namespace scratch_detail {
// Raw storage of `bytes`, aligned to `alignment`; at least 2 MB asks for huge pages (a hint:
// a fresh 16 MB buffer otherwise takes 4096 page faults on first touch, which measured a fifth
// of a 1M-splat prepare on this project's virtual development machine).
void* allocate(std::size_t bytes, std::size_t& alignment);
void release(void* p, std::size_t alignment);
}  // namespace scratch_detail

template <class T>
class ScratchArray {
 public:
  ScratchArray() = default;
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  ScratchArray(ScratchArray&& other) noexcept { *this = std::move(other); }
  ScratchArray& operator=(ScratchArray&& other) noexcept {
    std::swap(storage_, other.storage_);
    std::swap(capacity_, other.capacity_);
    std::swap(alignment_, other.alignment_);
    return *this;
  }
  ~ScratchArray() { free(); }

  // Room for `count` elements, contents undefined (those of a smaller earlier call are lost
  // when it grows).
  T* reserve(std::size_t count) {
    if (count > capacity_) {
      free();
      alignment_ = alignof(T);
      storage_ = static_cast<T*>(scratch_detail::allocate(count * sizeof(T), alignment_));
      capacity_ = count;
    }
    return storage_;
  }
  T* data() const { return storage_; }
  std::size_t capacity() const { return capacity_; }

 private:
  void free() {
    if (storage_) scratch_detail::release(storage_, alignment_);
    storage_ = nullptr;
    capacity_ = 0;
  }
  T* storage_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t alignment_ = 0;
};

}  // namespace psplat
