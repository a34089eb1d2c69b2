#include "model/layer_names.h"

#include <sstream>
#include <utility>

#include "model/error.h"

namespace psplat {

LayerSet parseLayers(const std::string& list, const std::string& what) {
  LayerSet set;
  std::stringstream in(list);
  std::string name;
  bool any = false;
  while (std::getline(in, name, ',')) {
    bool* flag = name == "depth" ? &set.depth : name == "normal" ? &set.normal : name == "id" ? &set.id : nullptr;
    if (!flag)
      throw Error(what + " names the layer \"" + name + "\" in \"" + list +
                  "\"; the layers are depth, normal and id, separated by commas");
    if (*flag) throw Error(what + " names the layer \"" + name + "\" twice in \"" + list + "\"");
    *flag = any = true;
  }
  if (!any || (!list.empty() && list.back() == ','))
    throw Error(what + " is \"" + list + "\"; give one or more of depth, normal and id, separated by commas");
  return set;
}

std::string toString(const LayerSet& layers) {
  std::string s;
  for (auto [on, name] : {std::pair{layers.depth, "depth"}, {layers.normal, "normal"}, {layers.id, "id"}})
    if (on) s += (s.empty() ? "" : ",") + std::string(name);
  return s;
}

}  // namespace psplat
