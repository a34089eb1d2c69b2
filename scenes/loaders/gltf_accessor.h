// One glTF accessor's elements as numbers, as the specification defines them: the buffer view's
// bytes (with its byte stride), zeros where the accessor has no buffer view, then the `sparse`
// values written over the elements its indices name. Integer data are normalised where the
// accessor says so (KHR_mesh_quantization's BYTE and SHORT included: max(c / 127, -1) and
// max(c / 32767, -1)). Every byte range is checked against its buffer view and buffer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace psplat {

struct AccessorData {
  std::size_t count = 0;
  int components = 0;
  std::vector<double> values;  // double: exact for every 32-bit index
  float at(std::size_t element, int component) const { return float(index(element, component)); }
  double index(std::size_t element, int component) const {
    return values[element * std::size_t(components) + std::size_t(component)];
  }
};

// Errors read "<origin>: <what> ..." (what: "mesh 0 primitive 1 POSITION").
AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& origin, const std::string& what);

}  // namespace psplat
