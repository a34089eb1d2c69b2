#include "app/headless.h"
#include "app/api_errors.h"

#include <chrono>
#include <cstring>

#include <Imath/half.h>

#include "engine/commands.h"
#include "engine/compute_renderer.h"
#include "engine/vk_check.h"
#include "model/names.h"

namespace psplat {

namespace {
constexpr Named<TargetFormat> kTargetFormatNames[] = {{TargetFormat::Rgba8, "rgba8"},
                                                      {TargetFormat::Rgba16, "rgba16"},
                                                      {TargetFormat::Rgba16f, "rgba16f"},
                                                      {TargetFormat::Rgba32f, "rgba32f"}};
}  // namespace

const char* toString(TargetFormat f) { return nameIn(kTargetFormatNames, f); }

TargetFormat parseTargetFormat(const std::string& name, const std::string& what) {
  return parseIn(kTargetFormatNames, name, what);
}

VkFormat vkFormat(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba8: return VK_FORMAT_R8G8B8A8_UNORM;
    case TargetFormat::Rgba16: return VK_FORMAT_R16G16B16A16_UNORM;
    case TargetFormat::Rgba16f: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case TargetFormat::Rgba32f: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

std::size_t bytesPerPixel(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba8: return 4;
    case TargetFormat::Rgba16: return 8;
    case TargetFormat::Rgba16f: return 8;
    case TargetFormat::Rgba32f: return 16;
  }
  return 0;
}

ImageData toImageData(const std::uint8_t* raw, VkExtent2D extent, TargetFormat format) {
  ImageData out;
  out.width = extent.width;
  out.height = extent.height;
  out.format = format;
  const std::size_t pixels = std::size_t(out.width) * out.height;
  out.raw.assign(raw, raw + pixels * bytesPerPixel(format));
  out.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels * 4; ++i) {
    switch (format) {
      case TargetFormat::Rgba8: out.rgba[i] = out.raw[i] / 255.0f; break;
      case TargetFormat::Rgba16: {
        std::uint16_t v;
        std::memcpy(&v, &out.raw[2 * i], 2);
        out.rgba[i] = v / 65535.0f;
        break;
      }
      case TargetFormat::Rgba16f: {
        Imath::half h;
        std::uint16_t bits;
        std::memcpy(&bits, &out.raw[2 * i], 2);
        h.setBits(bits);
        out.rgba[i] = float(h);
        break;
      }
      case TargetFormat::Rgba32f: std::memcpy(&out.rgba[i], &out.raw[4 * i], 4); break;
    }
  }
  return out;
}

HeadlessTarget::HeadlessTarget(Context& ctx, TargetFormat format, VkExtent2D extent) : ctx_(ctx), format_(format) {
  image_ = createColorTarget(ctx_, vkFormat(format), extent);
  readback_ = ImageReadback(ctx_, extent, bytesPerPixel(format), "read-back buffer");
  pool_ = createCommandPool(ctx_);
  cmd_ = allocateCommandBuffer(ctx_, pool_.get());
  fence_ = createFence(ctx_);
}

HeadlessTarget::~HeadlessTarget() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy their objects
}

double HeadlessTarget::submit(const std::function<void(VkCommandBuffer)>& recordInside,
                              const std::function<void(VkCommandBuffer)>& recordBefore,
                              const std::function<void(VkCommandBuffer)>& recordAfter) {
  beginOneTimeCommands(ctx_, cmd_);
  if (recordBefore) recordBefore(cmd_);
  imageBarrier(ctx_, cmd_, image_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  beginRendering(ctx_, cmd_, image_.view.get(), image_.extent, /*clear=*/true);
  recordInside(cmd_);
  vkCmdEndRendering(cmd_);
  if (recordAfter) recordAfter(cmd_);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  return submitAndWait(ctx_, cmd_, fence_.get());
}

HeadlessTimings HeadlessTarget::draw(SplatRenderer& renderer) {
  HeadlessTimings t;
  const bool layers = renderer.preparedSettings().layers;
  t.gpuMs = submit([&](VkCommandBuffer cmd) { renderer.recordDraws(cmd); },
                   [&](VkCommandBuffer cmd) { renderer.recordUpload(cmd); },
                   [&](VkCommandBuffer cmd) {
                     if (layers) renderer.recordLayers(cmd);
                   });
  return t;
}

HeadlessTimings HeadlessTarget::draw(ComputeSplatRenderer& renderer) {
  beginOneTimeCommands(ctx_, cmd_);
  imageBarrier(ctx_, cmd_, image_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  renderer.record(cmd_, image_.image.get(), image_.extent);
  // Leave the target as the raster path does, so that readback() serves both.
  imageBarrier(ctx_, cmd_, image_.image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  HeadlessTimings t;
  t.gpuMs = submitAndWait(ctx_, cmd_, fence_.get());
  return t;
}

HeadlessTimings HeadlessTarget::draw(Renderer& renderer) {
  beginOneTimeCommands(ctx_, cmd_);
  imageBarrier(ctx_, cmd_, image_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  FrameTarget target;
  target.image = image_.image.get();
  target.view = image_.view.get();
  target.extent = image_.extent;
  orThrow(renderer.record(cmd_, target));
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  HeadlessTimings t;
  t.gpuMs = submitAndWait(ctx_, cmd_, fence_.get());
  return t;
}

ImageData HeadlessTarget::readback(HeadlessTimings* timings) {
  const auto start = std::chrono::steady_clock::now();
  beginOneTimeCommands(ctx_, cmd_);
  imageBarrier(ctx_, cmd_, image_.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  readback_.record(cmd_, image_.image.get());
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  submitAndWait(ctx_, cmd_, fence_.get());
  ImageData out = toImageData(readback_.bytes(), image_.extent, format_);
  if (timings)
    timings->readbackMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psplat
