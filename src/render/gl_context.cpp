// Headless OpenGL 3.3 core context through EGL (surfaceless or an EGL device).
#include "palpebra/render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace palpebra::render {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error 0x" + std::to_string(e);
  }
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

Error fail(const std::string& what) {
  return Error{"headless OpenGL: " + what + " (EGL error: " + egl_error_name(eglGetError()) + ")"};
}

}  // namespace

Result<std::unique_ptr<GlContext>> GlContext::create_headless() {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext)
    return Error{"headless OpenGL: libEGL reports no client extensions; EGL 1.5 with "
                 "EGL_EXT_client_extensions is needed (install libegl1 and libegl-mesa0)"};
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display || !has_extension(client_ext, "EGL_EXT_platform_base"))
    return Error{"headless OpenGL: EGL_EXT_platform_base is missing from libEGL (client extensions: " +
                 std::string(client_ext) + ")"};

  const char* env = std::getenv("PALPEBRA_EGL_DEVICE");
  const std::string choice = env ? env : "";
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;

  auto open_device = [&](long index) -> Result<void> {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!query_devices || !has_extension(client_ext, "EGL_EXT_platform_device"))
      return Error{"headless OpenGL: EGL device " + std::to_string(index) +
                   " requested but libEGL lacks EGL_EXT_platform_device / EGL_EXT_device_enumeration"};
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) return fail("eglQueryDevicesEXT failed");
    if (index < 0 || index >= count)
      return Error{"headless OpenGL: PALPEBRA_EGL_DEVICE=" + std::to_string(index) + " but there are " +
                   std::to_string(count) + " EGL devices (valid: 0.." + std::to_string(count - 1) +
                   " or 'surfaceless')"};
    display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr);
    platform = "EGL device " + std::to_string(index);
    return {};
  };

  if (choice.empty() || choice == "surfaceless") {
    if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
      display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      platform = "EGL surfaceless";
    } else if (!choice.empty()) {
      return Error{"headless OpenGL: PALPEBRA_EGL_DEVICE=surfaceless but libEGL lacks "
                   "EGL_MESA_platform_surfaceless (install libegl-mesa0)"};
    } else if (auto r = open_device(0); !r) {
      return Error{"headless OpenGL: neither EGL_MESA_platform_surfaceless (install libegl-mesa0) nor an "
                   "EGL device is available: " + r.error().message};
    }
  } else {
    char* end = nullptr;
    const long index = std::strtol(choice.c_str(), &end, 10);
    if (end == choice.c_str() || *end != '\0')
      return Error{"headless OpenGL: PALPEBRA_EGL_DEVICE='" + choice +
                   "': expected 'surfaceless' or an EGL device number (0, 1, ...)"};
    if (auto r = open_device(index); !r) return r.error();
  }
  if (display == EGL_NO_DISPLAY) return fail("no EGL display for " + platform);

  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return fail("eglInitialize failed on " + platform);
  auto ctx = std::unique_ptr<GlContext>(new GlContext());
  ctx->display_ = display;
  ctx->platform_ = platform;

  if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed: desktop OpenGL is unavailable on " + platform);
  // Drawing goes to framebuffer objects, so any config (or none) will do.
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &n) || n < 1) {
    if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
      return fail("no EGL config for desktop OpenGL on " + platform + " and no EGL_KHR_no_config_context");
    config = nullptr;  // EGL_NO_CONFIG_KHR
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return fail("cannot create an OpenGL 3.3 core context on " + platform);
  ctx->context_ = context;
  if (auto r = ctx->make_current(); !r) return r.error();
  return ctx;
}

Result<void> GlContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_)))
    return fail("eglMakeCurrent without a surface failed on " + platform_ +
                " (EGL_KHR_surfaceless_context needed)");
  return {};
}

// OUR CHOICE: the context goes, the display stays initialised until the
// process exits (as most EGL programs leave it). An EGL display is one per
// platform and process, shared by every GlContext on it, and eglTerminate is
// not reference-counted: terminating it here would pull it from under another
// live context. Terminating it also made Mesa unload its driver, whose globals
// still held the driver's allocations, which LeakSanitizer then reported as
// leaks it could not attribute (the module was gone).
GlContext::~GlContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, static_cast<EGLContext>(context_));
    eglReleaseThread();
  }
}

}  // namespace palpebra::render
