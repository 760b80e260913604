#include "gl_context.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#ifdef ROTORWAKE_WITH_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace rotorwake::render::internal {
namespace {

// OSMesa needs a colour buffer to make a context current even though every pixel we keep is
// drawn into our own framebuffer object; a 1×1 buffer is enough.
class OsMesaContext final : public GlContext {
 public:
  ~OsMesaContext() override {
    if (context_ != nullptr) OSMesaDestroyContext(context_);
  }

  Status Init() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      return Status::Error("OSMesaCreateContextAttribs failed (GL 3.3 core not available)");
    }
    if (!MakeCurrent()) return Status::Error("OSMesaMakeCurrent failed");
    return Finish();
  }

  bool MakeCurrent() override {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }

 protected:
  void* GetProcAddress(const char* name) override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(4);
};

#ifdef ROTORWAKE_WITH_EGL
// EGL without a surface (EGL_KHR_surfaceless_context): a GPU device display when the driver
// offers one (EGL_EXT_platform_device), else Mesa's surfaceless platform.
class EglContext final : public GlContext {
 public:
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }

  Status Init() {
    if (!OpenDisplay()) {
      return Status::Unavailable(
          "EGL: no device or surfaceless display could be initialised (eglInitialize failed)");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
      return Status::Unavailable("EGL: eglBindAPI(EGL_OPENGL_API) failed");
    }
    // EGL_SURFACE_TYPE 0: we never create a surface; the default (EGL_WINDOW_BIT) would exclude
    // every config of a device or surfaceless display.
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                        EGL_NONE};
    EGLConfig config = nullptr;
    EGLint config_count = 0;
    if (eglChooseConfig(display_, config_attributes, &config, 1, &config_count) != EGL_TRUE ||
        config_count == 0) {
      return Status::Unavailable("EGL: no config with EGL_OPENGL_BIT");
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) {
      return Status::Unavailable("EGL: eglCreateContext (GL 3.3 core) failed");
    }
    if (!MakeCurrent()) {
      return Status::Unavailable("EGL: eglMakeCurrent without a surface failed");
    }
    return Finish();
  }

  bool MakeCurrent() override {
    return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }

 protected:
  void* GetProcAddress(const char* name) override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }

 private:
  bool TryInitialize(EGLDisplay display) {
    if (display == EGL_NO_DISPLAY) return false;
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) return false;
    display_ = display;
    return true;
  }

  bool OpenDisplay() {
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (query_devices != nullptr) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (query_devices(8, devices, &count) == EGL_TRUE) {
        for (EGLint i = 0; i < count; ++i) {
          if (TryInitialize(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr))) {
            return true;
          }
        }
      }
    }
    return TryInitialize(
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};
#endif  // ROTORWAKE_WITH_EGL

}  // namespace

Status GlContext::Create(GlBackend backend, std::unique_ptr<GlContext>* context) {
  context->reset();
  if (backend == GlBackend::kOsMesa) {
    auto osmesa = std::make_unique<OsMesaContext>();
    if (Status status = osmesa->Init(); !status.ok()) return status;
    *context = std::move(osmesa);
    return Status::Ok();
  }
#ifdef ROTORWAKE_WITH_EGL
  auto egl = std::make_unique<EglContext>();
  if (Status status = egl->Init(); !status.ok()) return status;
  *context = std::move(egl);
  return Status::Ok();
#else
  return Status::Unavailable("built without EGL (ROTORWAKE_WITH_EGL=OFF)");
#endif
}

Status GlContext::Finish() {
  std::string error;
  if (!gl_.Load([this](const char* name) { return GetProcAddress(name); }, &error)) {
    return Status::Error(error);
  }
  const auto text = [this](GLenum name) {
    const GLubyte* value = gl_.glGetString(name);
    return value == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(value));
  };
  description_ = text(GL_RENDERER) + " / " + text(GL_VERSION);
  return Status::Ok();
}

}  // namespace rotorwake::render::internal
