#include "app/viewer/view_modes.h"

#include <algorithm>

namespace psplat {
namespace {

// A key that steps `field` (selected from the modes by `get`) through `values` in order.
template <class T, class Get>
ModeKey cycling(char key, const char* mode, Get get, std::vector<T> values) {
  std::string names;
  for (const T& v : values) names += (names.empty() ? "" : ", ") + std::string(toString(v));
  return {key, mode, names,
          [get, values](ViewModes& m) {
            T& field = get(m);
            const auto it = std::find(values.begin(), values.end(), field);
            field = (it == values.end() || it + 1 == values.end()) ? values.front() : *(it + 1);
          },
          [get](const ViewModes& m) { return std::string(toString(get(const_cast<ViewModes&>(m)))); },
          [get, mode](const ViewModes& m) {
            return std::string("--") + mode + " " + toString(get(const_cast<ViewModes&>(m)));
          }};
}

}  // namespace

const std::vector<ModeKey>& modeKeys() {
  static const std::vector<ModeKey> keys = {
      cycling<AAMode>('1', "aa", [](ViewModes& m) -> AAMode& { return m.settings.aa; },
                      {AAMode::None, AAMode::Swan, AAMode::Ewa, AAMode::Mip}),
      cycling<KernelType>('2', "kernel", [](ViewModes& m) -> KernelType& { return m.settings.kernel; },
                          {KernelType::Gaussian, KernelType::Cubic}),
      cycling<FootprintMode>('3', "footprint", [](ViewModes& m) -> FootprintMode& { return m.settings.footprint; },
                             {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact}),
      // Another compositing operator is one more value here.
      cycling<Composite>('4', "composite", [](ViewModes& m) -> Composite& { return m.settings.composite; },
                         {Composite::Over, Composite::Xray, Composite::Under}),
      cycling<TargetFormat>('5', "format", [](ViewModes& m) -> TargetFormat& { return m.format; },
                            {TargetFormat::Rgba8, TargetFormat::Rgba16, TargetFormat::Rgba16f, TargetFormat::Rgba32f}),
      cycling<Backend>('6', "backend", [](ViewModes& m) -> Backend& { return m.settings.backend; },
                       {Backend::Raster, Backend::Compute}),
      {'k', "k line", "off, on", [](ViewModes& m) { m.settings.showK = !m.settings.showK; },
       [](const ViewModes& m) { return std::string(m.settings.showK ? "on" : "off"); },
       [](const ViewModes& m) { return std::string(m.settings.showK ? "--show-k" : ""); }},
  };
  return keys;
}

std::string describeModes(const ViewModes& modes) {
  std::string text;
  for (const ModeKey& k : modeKeys()) text += (text.empty() ? "" : ", ") + k.mode + " " + k.value(modes);
  return text;
}

std::string renderFlags(const ViewModes& modes) {
  std::string flags;
  for (const ModeKey& k : modeKeys()) {
    const std::string flag = k.flag(modes);
    if (!flag.empty()) flags += (flags.empty() ? "" : " ") + flag;
  }
  return flags;
}

}  // namespace psplat
