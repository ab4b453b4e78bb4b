// The part of OSMesa's C interface that GlContext uses, declared here so that fingergait
// builds where <GL/osmesa.h> no longer exists (Mesa removed OSMesa in 25.1). libOSMesa is
// loaded with dlopen at run time; these are the types of the symbols looked up there and
// the attribute values of Mesa's osmesa.h (stable since Mesa 3.5 / 11.2). Private to
// render/.
#pragma once

#include <GL/gl.h>

namespace fingergait::render::osmesa {

struct Context;  // struct osmesa_context, opaque
using ContextHandle = Context*;
using Proc = void (*)();

// OSMesaCreateContextAttribs(const int* attribList, OSMesaContext sharelist)
using CreateContextAttribsFn = ContextHandle (*)(const int* attrib_list, ContextHandle share);
// OSMesaCreateContextExt(format, depthBits, stencilBits, accumBits, sharelist)
using CreateContextExtFn = ContextHandle (*)(GLenum format, GLint depth_bits, GLint stencil_bits,
                                             GLint accum_bits, ContextHandle share);
// OSMesaMakeCurrent(ctx, buffer, type, width, height)
using MakeCurrentFn = GLboolean (*)(ContextHandle ctx, void* buffer, GLenum type, GLsizei width,
                                    GLsizei height);
using GetCurrentContextFn = ContextHandle (*)();
using DestroyContextFn = void (*)(ContextHandle ctx);
using GetProcAddressFn = Proc (*)(const char* name);

// Attribute names and values (osmesa.h).
inline constexpr int kFormat = 0x22;               // OSMESA_FORMAT
inline constexpr int kRgba = GL_RGBA;              // OSMESA_RGBA
inline constexpr int kDepthBits = 0x30;            // OSMESA_DEPTH_BITS
inline constexpr int kStencilBits = 0x31;          // OSMESA_STENCIL_BITS
inline constexpr int kAccumBits = 0x32;            // OSMESA_ACCUM_BITS
inline constexpr int kProfile = 0x33;              // OSMESA_PROFILE
inline constexpr int kCoreProfile = 0x34;          // OSMESA_CORE_PROFILE
inline constexpr int kContextMajorVersion = 0x36;  // OSMESA_CONTEXT_MAJOR_VERSION
inline constexpr int kContextMinorVersion = 0x37;  // OSMESA_CONTEXT_MINOR_VERSION

}  // namespace fingergait::render::osmesa
