// What the commands that draw with the engine share beyond the scene flags: the render options
// the scene flags imply, --format and --device (each defined once, here), and reporting
// validation messages.
#pragma once

#include <string>
#include <vector>

#include "app/cli/scene_flags.h"
#include "app/render.h"
#include "engine/device_workarounds.h"

namespace psplat::cli {

// The engine's options from the shared flags (unset ones leave the scene's choice).
RenderOptions renderOptionsFrom(const SceneFlags& flags, TargetFormat format);

// --format: the offscreen target's format.
void addFormatFlag(CLI::App& app, TargetFormat& format);
// --device NAME: sets context.deviceName. `purpose`, when given, opens the help's description
// ("the Vulkan device for --compare-gpu").
void addDeviceFlag(CLI::App& app, ContextOptions& context, const std::string& purpose = "");
// --bin-pixels N (bench: N,N,...): the compute backend's pixels per bin, 8, 16, 32 or 64
// (RenderSettings::binPixels); not given, the device's subgroup size clamped to [8, 64].
void addBinPixelsFlag(CLI::App& app, int& binPixels);
void addBinPixelsFlag(CLI::App& app, std::vector<int>& list);  // a comma list, each timed
// Both, under the help heading "Engine options" (render and flythrough).
void addEngineFlags(CLI::App& app, TargetFormat& format, ContextOptions& context);

// Say on standard error, once per process however many frames or renderers follow, what psplat
// works around on the device named `device` (`workarounds`: FrameStats::workarounds, or
// rasterWorkarounds of the device's name), one sentence each (docs/cli.md).
void noteWorkarounds(const std::string& device, const std::vector<std::string>& workarounds);

// Print every validation message and a closing sentence; true when there was any (exit code 3).
// A library Error's sentence as the psplat program words it. The library's messages name the
// API fields a host sets (RenderSettings::backend); where the program sets one from a flag, the
// user reads that flag instead (--backend raster).
std::string flagWording(std::string message);

bool reportValidation(const Context& ctx, const char* command);

}  // namespace psplat::cli
