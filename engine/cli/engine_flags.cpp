#include "engine/cli/engine_flags.h"

#include <cstdio>
#include <string>

namespace psplat::cli {

RenderOptions renderOptionsFrom(const SceneFlags& flags, TargetFormat format) {
  RenderOptions options;
  options.aa = flags.aa;
  options.footprint = flags.footprint;
  options.composite = flags.composite;
  options.kernel = flags.kernel;
  options.showK = flags.showK;
  options.format = format;
  if (flags.lutEntries) options.lutEntries = flags.lutEntries;
  return options;
}

bool parseEngineFlag(int argc, char** argv, int& i, TargetFormat& format, ContextOptions& context) {
  const std::string arg = argv[i];
  if (arg != "--format" && arg != "--device") return false;
  if (i + 1 >= argc) throw UsageError(arg + " needs a value");
  const std::string value = argv[++i];
  if (arg == "--device") {
    context.deviceName = value;
    return true;
  }
  try {
    format = parseTargetFormat(value, arg);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  return true;
}

const char* engineFlagsHelp() {
  return "  --format rgba8|rgba16|rgba16f|rgba32f  offscreen target format (default rgba8)\n"
         "  --device NAME          use the Vulkan device whose name contains NAME (default: a GPU, else lavapipe)\n";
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
