// An enumeration's names in one table that serves both directions: the name of a value, and the
// value of a name, with the one sentence psplat gives for a name it does not know:
//   "<what> is \"<name>\"; it must be a, b or c"
// model/scene.cpp names the scene's choices so, app/ its target formats and trade-off axes.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "model/error.h"

namespace psplat {

template <class E>
using Named = std::pair<E, const char*>;

// The name of `value`, "?" for a value the table lacks.
template <class E, std::size_t N>
const char* nameIn(const Named<E> (&table)[N], E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

// "a, b or c": the table's names in order, for messages.
template <class E, std::size_t N>
std::string namesIn(const Named<E> (&table)[N]) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) text += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + table[i].second;
  return text;
}

// The value named `name`; Error naming `what` for a name the table lacks.
template <class E, std::size_t N>
E parseIn(const Named<E> (&table)[N], const std::string& name, const std::string& what) {
  for (const auto& [v, n] : table)
    if (name == n) return v;
  throw Error(what + " is \"" + name + "\"; it must be " + namesIn(table));
}

}  // namespace psplat
