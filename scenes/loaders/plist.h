// XML property lists (Apple's DTD, as Python's plistlib writes them, InVesalius's main.plist
// among them): dict, array, key, string, integer, real, true, false, date, data. The XML
// declaration, DOCTYPE, comments, CDATA and the five predefined and numeric character references
// are understood; nothing else of XML. Internal to psplat's loaders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace psplat::loaders::detail {

struct PlistValue {
  enum class Kind { Dict, Array, String, Integer, Real, True, False, Date, Data };
  Kind kind = Kind::String;
  std::string text;               // string, integer, real, date, data
  std::vector<std::string> keys;  // dict: keys[i] names items[i]
  std::vector<PlistValue> items;  // dict values, array items

  const PlistValue* find(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &items[i];
    return nullptr;
  }
};

// The value as a message shows it: "a dict", [1, 2, 3], "text", true, ...
std::string describe(const PlistValue& v);

// The one value of the property list document at `data`. Error "<where> is not a property list
// psplat reads: ..." with the byte where it went wrong.
PlistValue parsePlist(const std::uint8_t* data, std::size_t size, const std::string& where);

}  // namespace psplat::loaders::detail
