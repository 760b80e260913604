#pragma once
// A current GL 3.3 core context with no window system behind it: OSMesa (always built) or EGL
// (surfaceless / device platform, built with ROTORWAKE_WITH_EGL). Private to rotorwake::render.
#include <memory>
#include <string>

#include "gl_functions.h"
#include "rotorwake/render/gl_backend.h"
#include "rotorwake/status.h"

namespace rotorwake::render::internal {

class GlContext {
 public:
  virtual ~GlContext() = default;

  // Creates the context, makes it current on this thread and loads `gl()`. EGL failures that
  // mean "no usable display/device" come back as Status::Unavailable with the reason.
  static Status Create(GlBackend backend, std::unique_ptr<GlContext>* context);

  virtual bool MakeCurrent() = 0;
  const GlFunctions& gl() const { return gl_; }
  // "GL_RENDERER / GL_VERSION" of the context, for logs and PNG metadata.
  const std::string& description() const { return description_; }

 protected:
  virtual void* GetProcAddress(const char* name) = 0;
  // Loads the entry points and fills description_.
  Status Finish();

 private:
  GlFunctions gl_;
  std::string description_;
};

}  // namespace rotorwake::render::internal
