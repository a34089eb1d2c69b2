// The bridge between the public API (psplat/psplat.h) and the engine's internals: the Status a
// thrown Error becomes, the guard every public call runs its body in, and, for psplat's own
// application and tests, the internal objects behind an Engine or a Renderer. Internal: not
// installed.
#pragma once

#include <memory>
#include <utility>

#include <psplat/psplat.h>

#include "engine/compute_renderer.h"
#include "engine/context.h"
#include "engine/splat_renderer.h"
#include "model/error.h"

namespace psplat {

// The Status of the exception being handled (call inside a catch block): an Error keeps its
// sentence, its kind becomes the code and a failed Vulkan call's result the vkResult.
Status currentStatus();

template <class F>
Status guardStatus(F&& body) {
  try {
    body();
    return {};
  } catch (...) {
    return currentStatus();
  }
}

template <class T, class F>
Result<T> guardResult(F&& body) {
  try {
    return Result<T>(body());
  } catch (...) {
    return Result<T>(currentStatus());
  }
}

struct Engine::Impl {
  std::unique_ptr<Context> owned;  // null for an engine over a context its caller keeps
  Context* ctx = nullptr;
};

struct Renderer::Impl {
  Context* ctx = nullptr;
  RendererOptions options;
  std::unique_ptr<SplatRenderer> raster;          // Backend::Raster
  std::unique_ptr<ComputeSplatRenderer> compute;  // Backend::Compute
};

struct ApiAccess {
  static Engine engine(std::unique_ptr<Engine::Impl> impl) { return Engine(std::move(impl)); }
  static Renderer renderer(std::unique_ptr<Renderer::Impl> impl) { return Renderer(std::move(impl)); }
};

// An Engine over a Context that its caller keeps alive (psplat's application, which makes its
// Context itself): the public Renderer then draws on it.
Engine borrowEngine(Context& ctx);
inline Context& contextOf(const Engine& engine) { return *engine.impl()->ctx; }

}  // namespace psplat
