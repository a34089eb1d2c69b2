// The viewer's screenshots: the last frame's offscreen target read back and written as render -o
// would write it, and the render command that draws the same image.
#include <cstdio>
#include <filesystem>

#include "app/image_io.h"
#include "app/viewer/viewer_state.h"
#include "engine/commands.h"
#include "engine/readback.h"
#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {

using namespace viewer;

std::string Viewer::State::nextScreenshotName() const {
  // PNG holds rgba8 exactly; the wider formats are written as EXR, as render -o OUT.exr would.
  const char* ext = modes.format == TargetFormat::Rgba8 ? ".png" : ".exr";
  for (int n = 1;; ++n) {
    char name[64];
    std::snprintf(name, sizeof name, "psplat-view-%04d%s", n, ext);
    std::error_code ec;
    if (!std::filesystem::exists(name, ec)) return name;
  }
}

void Viewer::State::screenshot(const std::string& path) {
  if (last < 0) throw Error("no frame has been drawn yet to take a screenshot of");
  checkImagePath(path);
  FrameSlot& slot = slots[last];
  const VkFence frameFence = slot.done.get();
  PSPLAT_VK_CHECK(vkWaitForFences(ctx->device(), 1, &frameFence, VK_TRUE, UINT64_MAX));
  const VkExtent2D extent = slot.target.extent;
  const ImageReadback readback(*ctx, extent, bytesPerPixel(slot.targetFormat), "screenshot read-back buffer");
  beginOneTimeCommands(*ctx, shotCmd);
  readback.record(shotCmd, slot.target.image.get());
  PSPLAT_VK_CHECK(vkEndCommandBuffer(shotCmd));
  submitAndWait(*ctx, shotCmd, shotFence.get());
  writeImage(path, toImageData(readback.bytes(), extent, slot.targetFormat));

  // The render command that draws the same image, for the user and the tests.
  const Camera& c = slot.camera;
  std::string again = "psplat render " + options.sceneName + " --size " + std::to_string(extent.width) + "x" +
                      std::to_string(extent.height) + " --eye " + triple(c.eye) + " --target " + triple(c.target) +
                      " --fov " + number(c.fovYDeg) + " " + renderFlags(slot.modes);
  if (slot.modes.settings.spheres) again += " --spheres";
  if (slot.modes.settings.lutEntries != kDefaultLutEntries)
    again += " --lut-entries " + std::to_string(slot.modes.settings.lutEntries);
  again += " -o " + path;
  std::string note;
  if (c.up != options.scene.camera.up) note = " (with up " + triple(c.up) + ", which render takes only from a scene file)";
  std::printf("psplat view: wrote %s (frame %ld), the image of: %s%s\n", path.c_str(), slot.frame + 1, again.c_str(),
              note.c_str());
  std::fflush(stdout);
}

}  // namespace psplat
