// The one exception psplat's libraries throw: every user-facing failure carries one sentence
// that names the file (or API field), the field and the value that is wrong.
#pragma once

#include <stdexcept>

namespace psplat {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace psplat
