// OSMesa, loaded only when something is rendered. libOSMesa pulls in libLLVM (llvmpipe), whose
// load-time relocations and static constructors cost every kicklab process about 45 MB of RSS, in
// every worker, even though only `render` and `bench render` draw. So kicklab_render defines the
// GL and OSMesa entry points the renderer calls as forwarders that dlopen OSMesa on first use, and
// the kicklab binary links with --as-needed (tools/CMakeLists.txt), which then drops libOSMesa from
// its needed libraries. A GL call added to render/ without a forwarder here still links and works:
// OSMesa is then simply loaded at start-up again (and `bench episode` shows the RSS).
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace {

void* OsMesaSymbol(const char* name) {
  static void* const lib = [] {
    void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!h) h = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    return h;
  }();
  if (!lib) throw std::runtime_error(std::string("render: cannot load libOSMesa: ") + dlerror());
  void* f = dlsym(lib, name);
  if (!f) throw std::runtime_error(std::string("render: libOSMesa lacks ") + name);
  return f;
}

template <typename F>
F Resolve(const char* name) {
  void* p = OsMesaSymbol(name);
  F f;
  static_assert(sizeof f == sizeof p);
  std::memcpy(&f, &p, sizeof f);  // object to function pointer, as dlsym's contract allows
  return f;
}

}  // namespace

// the real function is resolved once; decltype keeps each forwarder's signature the header's
#define KICKLAB_FORWARD(ret, name, params, args)                               \
  extern "C" ret GLAPIENTRY name params {                                      \
    static const auto real = Resolve<decltype(&name)>(#name);                  \
    return real args;                                                          \
  }

KICKLAB_FORWARD(OSMesaContext, OSMesaCreateContextExt,
                (GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext share),
                (format, depth, stencil, accum, share))
KICKLAB_FORWARD(OSMesaContext, OSMesaCreateContextAttribs, (const int* attribs, OSMesaContext share),
                (attribs, share))
KICKLAB_FORWARD(OSMesaContext, OSMesaGetCurrentContext, (void), ())
KICKLAB_FORWARD(GLboolean, OSMesaMakeCurrent,
                (OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height),
                (ctx, buffer, type, width, height))
KICKLAB_FORWARD(void, glBlendFunc, (GLenum s, GLenum d), (s, d))
KICKLAB_FORWARD(void, glClear, (GLbitfield mask), (mask))
KICKLAB_FORWARD(void, glClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a), (r, g, b, a))
KICKLAB_FORWARD(void, glClearDepth, (GLclampd depth), (depth))
KICKLAB_FORWARD(void, glColor4fv, (const GLfloat* v), (v))
KICKLAB_FORWARD(void, glColorMaterial, (GLenum face, GLenum mode), (face, mode))
KICKLAB_FORWARD(void, glColorPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* p),
                (size, type, stride, p))
KICKLAB_FORWARD(void, glDepthFunc, (GLenum func), (func))
KICKLAB_FORWARD(void, glDepthMask, (GLboolean flag), (flag))
KICKLAB_FORWARD(void, glDisable, (GLenum cap), (cap))
KICKLAB_FORWARD(void, glDisableClientState, (GLenum cap), (cap))
KICKLAB_FORWARD(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count))
KICKLAB_FORWARD(void, glDrawElements, (GLenum mode, GLsizei count, GLenum type, const GLvoid* i),
                (mode, count, type, i))
KICKLAB_FORWARD(void, glEnable, (GLenum cap), (cap))
KICKLAB_FORWARD(void, glEnableClientState, (GLenum cap), (cap))
KICKLAB_FORWARD(void, glFinish, (void), ())
KICKLAB_FORWARD(void, glLightModelfv, (GLenum pname, const GLfloat* params), (pname, params))
KICKLAB_FORWARD(void, glLightModeli, (GLenum pname, GLint param), (pname, param))
KICKLAB_FORWARD(void, glLightfv, (GLenum light, GLenum pname, const GLfloat* params),
                (light, pname, params))
KICKLAB_FORWARD(void, glLoadMatrixd, (const GLdouble* m), (m))
KICKLAB_FORWARD(void, glMatrixMode, (GLenum mode), (mode))
KICKLAB_FORWARD(void, glNormalPointer, (GLenum type, GLsizei stride, const GLvoid* p),
                (type, stride, p))
KICKLAB_FORWARD(void, glShadeModel, (GLenum mode), (mode))
KICKLAB_FORWARD(void, glVertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* p),
                (size, type, stride, p))
KICKLAB_FORWARD(void, glViewport, (GLint x, GLint y, GLsizei width, GLsizei height),
                (x, y, width, height))
