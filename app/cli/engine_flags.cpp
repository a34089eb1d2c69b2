#include "app/cli/engine_flags.h"

#include <cstdio>
#include <string>
#include <utility>

#include "engine/device_workarounds.h"

namespace psplat::cli {

RenderOptions renderOptionsFrom(const SceneFlags& flags, TargetFormat format) {
  RenderOptions options;
  options.aa = flags.aa;
  options.footprint = flags.footprint;
  options.composite = flags.composite;
  options.kernel = flags.kernel;
  options.showK = flags.showK;
  options.spheres = flags.spheres;
  options.format = format;
  if (flags.lutEntries) options.lutEntries = flags.lutEntries;
  return options;
}

void addFormatFlag(CLI::App& app, TargetFormat& format) {
  addValueOption(app, "--format", "rgba8|rgba16|rgba16f|rgba32f",
                 "offscreen target format: 8- or 16-bit UNORM, half or single float (default: rgba8)",
                 [&format](const std::string& v) { format = parseTargetFormat(v, "--format"); });
}

void addDeviceFlag(CLI::App& app, ContextOptions& context, const std::string& purpose) {
  const std::string what =
      "use the Vulkan device whose name contains NAME (default: PSPLAT_DEVICE's, else a GPU, else lavapipe)";
  addValueOption(app, "--device", "NAME", purpose.empty() ? what : purpose + ": " + what,
                 [&context](const std::string& v) {
                   context.deviceName = v;
                   context.deviceNameSource = "--device";
                 });
}

namespace {

int parseBinPixels(const std::string& text) {
  const long pixels = parseInteger(text, "--bin-pixels", 0, 1L << 20);
  if (pixels != 8 && pixels != 16 && pixels != 32 && pixels != 64)
    throw UsageError("--bin-pixels is " + text + "; it must be 8, 16, 32 or 64");
  return int(pixels);
}

const char* const kBinPixelsHelp =
    "compute backend: pixels per bin, 8 (4x2), 16 (4x4), 32 (8x4) or 64 (8x8); --bin-width W makes it W wide "
    "(default: the device's subgroup size clamped to [8, 64], 8 on lavapipe)";

}  // namespace

void addBinPixelsFlag(CLI::App& app, int& binPixels) {
  addValueOption(app, "--bin-pixels", "N", kBinPixelsHelp,
                 [&binPixels](const std::string& v) { binPixels = parseBinPixels(v); });
}

void addBinPixelsFlag(CLI::App& app, std::vector<int>& list) {
  addValueOption(app, "--bin-pixels", "N,N,...", std::string("a comma list, each timed: ") + kBinPixelsHelp,
                 [&list](const std::string& text) {
                   list.clear();
                   for (const std::string& v : splitList(text, "--bin-pixels")) list.push_back(parseBinPixels(v));
                 });
}

void addEngineFlags(CLI::App& app, TargetFormat& format, ContextOptions& context) {
  startGroup(app, "Engine options");
  addFormatFlag(app, format);
  addDeviceFlag(app, context);
}

std::string flagWording(std::string message) {
  // The library's phrase, and the flag the program sets it from. ContextOptions::deviceName is
  // not here: --device names itself through ContextOptions::deviceNameSource.
  static const std::pair<const char*, const char*> kFlags[] = {
      {"RenderSettings::backend = Backend::Raster", "--backend raster"},
      {"choose another target format", "choose another --format"},
      {"the chosen SplatUnitConfig::rounding", "--rounding"},
      {"the compute policy (simulateCompute)", "--policy compute"},
  };
  for (const auto& [phrase, flag] : kFlags)
    for (std::size_t at = message.find(phrase); at != std::string::npos; at = message.find(phrase, at))
      message.replace(at, std::string(phrase).size(), flag);
  return message;
}

void noteWorkarounds(const std::string& device, const std::vector<std::string>& workarounds) {
  static bool noted = false;
  if (noted || workarounds.empty()) return;
  noted = true;
  for (const std::string& w : workarounds) {
    if (w == kLavapipeVectorWidthWorkaround)
      std::fprintf(stderr,
                   "psplat: Mesa's on-disk shader cache does not tell llvmpipe's vector widths apart, so psplat "
                   "keys its vertex shader to this device's width, %u bits (docs/lavapipe.md#vector-widths)\n",
                   llvmpipeVectorBits(device));
    else
      std::fprintf(stderr, "psplat: working around %s on %s\n", w.c_str(), device.c_str());
  }
}

bool reportValidation(const Context& ctx, const char* command) {
  const auto messages = ctx.validationMessages();
  if (messages.empty()) return false;
  for (const auto& m : messages) std::fprintf(stderr, "validation: %s\n", m.c_str());
  std::fprintf(stderr, "psplat %s: Vulkan validation reported %zu message(s); nothing was written\n", command,
               messages.size());
  return true;
}

}  // namespace psplat::cli
