#include "scenes/loaders/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <tiny_gltf.h>

#include "model/error.h"
#include "scenes/loaders/raw_data.h"

namespace psplat {
namespace {

// A buffer view's bytes, once it is known to lie inside its buffer.
struct ViewBytes {
  const unsigned char* data = nullptr;
  std::size_t length = 0;
  std::size_t stride = 0;  // 0: tightly packed
};

ViewBytes viewBytes(const tinygltf::Model& model, int index, const std::string& at, const char* whose) {
  if (index < 0 || std::size_t(index) >= model.bufferViews.size())
    throw Error(at + " " + whose + " names buffer view " + std::to_string(index) + ", which does not exist");
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(index)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
    throw Error(at + " has a buffer view naming buffer " + std::to_string(view.buffer) + ", which does not exist");
  const std::vector<unsigned char>& buffer = model.buffers[std::size_t(view.buffer)].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    throw Error(at + " has a buffer view reaching past the end of its buffer (" + std::to_string(buffer.size()) +
                " bytes)");
  return {buffer.data() + view.byteOffset, view.byteLength, view.byteStride};
}

// Whether `count` elements of `elementBytes`, `stride` apart from `offset`, lie in `length` bytes.
bool fits(std::size_t length, std::size_t offset, std::size_t count, std::size_t stride, std::size_t elementBytes,
          const std::string& origin, const std::string& what) {
  if (count == 0) return offset <= length;
  const std::size_t span = checkedProduct(count - 1, stride, origin, what);
  return offset <= length && span <= length - offset && elementBytes <= length - offset - span;
}

double component(const unsigned char* p, int type, bool normalized, const std::string& at) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t x; std::memcpy(&x, p, 1); return normalized ? std::max(x / 127.0f, -1.0f) : x; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { std::uint8_t x; std::memcpy(&x, p, 1); return normalized ? x / 255.0f : x; }
    case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t x; std::memcpy(&x, p, 2); return normalized ? std::max(x / 32767.0f, -1.0f) : x; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t x; std::memcpy(&x, p, 2); return normalized ? x / 65535.0f : x; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t x; std::memcpy(&x, p, 4); return x; }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float x; std::memcpy(&x, p, 4); return x; }
    default: throw Error(at + " has an accessor of component type " + std::to_string(type) + ", which psplat does not read");
  }
}

// `count` elements of `components` components from `base`, `stride` bytes apart, into `out`.
void decode(const unsigned char* base, std::size_t count, std::size_t stride, int components, int componentSize,
            int type, bool normalized, const std::string& at, double* out) {
  for (std::size_t e = 0; e < count; ++e)
    for (int c = 0; c < components; ++c) {
      const double v = component(base + e * stride + std::size_t(c * componentSize), type, normalized, at);
      if (!std::isfinite(v)) throw Error(at + " element " + std::to_string(e) + " is not finite");
      out[e * std::size_t(components) + std::size_t(c)] = v;
    }
}

void applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int componentSize, AccessorData& out,
                 const std::string& origin, const std::string& what) {
  const std::string at = origin + ": " + what;
  const auto& sparse = a.sparse;
  if (sparse.count < 0 || std::size_t(sparse.count) > a.count)
    throw Error(at + " has " + std::to_string(sparse.count) + " sparse values, more than its " +
                std::to_string(a.count) + " elements or fewer than none");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    throw Error(at + " has a sparse byteOffset below zero");
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw Error(at + " has sparse indices of component type " + std::to_string(indexType) +
                ", not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const std::size_t n = std::size_t(sparse.count);
  const std::size_t indexBytes = std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(indexType)));
  const std::size_t elementBytes = std::size_t(componentSize) * std::size_t(out.components);
  const ViewBytes indices = viewBytes(model, sparse.indices.bufferView, at, "sparse indices");
  const ViewBytes values = viewBytes(model, sparse.values.bufferView, at, "sparse values");
  // Sparse data are tightly packed, whatever the views' byteStride says.
  if (!fits(indices.length, std::size_t(sparse.indices.byteOffset), n, indexBytes, indexBytes, origin, what))
    throw Error(at + " has " + std::to_string(n) + " sparse indices reaching past the end of their " +
                std::to_string(indices.length) + "-byte buffer view");
  if (!fits(values.length, std::size_t(sparse.values.byteOffset), n, elementBytes, elementBytes, origin, what))
    throw Error(at + " has " + std::to_string(n) + " sparse values reaching past the end of their " +
                std::to_string(values.length) + "-byte buffer view");
  std::vector<double> replaced(n * std::size_t(out.components));
  decode(values.data + sparse.values.byteOffset, n, elementBytes, out.components, componentSize, a.componentType,
         a.normalized, at + " sparse value", replaced.data());
  for (std::size_t s = 0; s < n; ++s) {
    const double i = component(indices.data + std::size_t(sparse.indices.byteOffset) + s * indexBytes, indexType, false, at);
    if (!(i < double(a.count)))
      throw Error(at + " sparse index " + std::to_string(s) + " is " + std::to_string(std::uint64_t(i)) +
                  ", outside its " + std::to_string(a.count) + " elements");
    std::copy_n(replaced.begin() + std::ptrdiff_t(s * std::size_t(out.components)), out.components,
                out.values.begin() + std::ptrdiff_t(std::size_t(i) * std::size_t(out.components)));
  }
}

}  // namespace

AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& origin, const std::string& what) {
  const std::string at = origin + ": " + what;
  if (index < 0 || std::size_t(index) >= model.accessors.size())
    throw Error(at + " names accessor " + std::to_string(index) + ", which does not exist");
  const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
  const int componentSize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
  if (componentSize <= 0 || components <= 0 || components > 4)
    throw Error(at + " has an accessor of unsupported type or component type");
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_INT || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
    throw Error(at + " has an accessor of component type " + std::to_string(a.componentType) + ", which psplat does not read");
  AccessorData out;
  out.count = a.count;
  out.components = components;
  const std::size_t elementBytes = std::size_t(componentSize) * std::size_t(components);
  requireMemory(checkedProduct(checkedProduct(a.count, std::size_t(components), origin, what), sizeof(double), origin, what),
                origin, what);
  out.values.assign(a.count * std::size_t(components), 0.0);  // no buffer view: zeros, as the specification says
  if (a.bufferView >= 0) {
    const ViewBytes view = viewBytes(model, a.bufferView, at, "accessor");
    const std::size_t stride = view.stride ? view.stride : elementBytes;
    if (stride < elementBytes) throw Error(at + " has a byte stride smaller than its elements");
    if (!fits(view.length, a.byteOffset, a.count, stride, elementBytes, origin, what))
      throw Error(at + " has an accessor of " + std::to_string(a.count) + " elements reaching past the end of its " +
                  std::to_string(view.length) + "-byte buffer view");
    decode(view.data + a.byteOffset, a.count, stride, components, componentSize, a.componentType, a.normalized, at,
           out.values.data());
  }
  if (a.sparse.isSparse) applySparse(model, a, componentSize, out, origin, what);
  return out;
}

}  // namespace psplat
