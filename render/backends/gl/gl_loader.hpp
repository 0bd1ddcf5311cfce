#pragma once
// A hand-written table of the OpenGL 3.3 core entry points the renderer uses, filled through
// the active backend's OSMesaGetProcAddress / eglGetProcAddress. Calling GL through libGL's
// dispatch (glvnd) would not reach an OSMesa context, so nothing here links libGL.

#include <GL/glcorearb.h>

#include "render/backends/gl/gl_context.hpp"

namespace kinviz::render {

// X(name) for every GL function in the table; the member is the name without the "gl" prefix.
// clang-format off
#define KINVIZ_GL_FUNCTIONS(X) \
  X(GetError, GETERROR) \
  X(GetIntegerv, GETINTEGERV) \
  X(GetString, GETSTRING) \
  X(Viewport, VIEWPORT) \
  X(Scissor, SCISSOR) \
  X(ClearColor, CLEARCOLOR) \
  X(ClearDepth, CLEARDEPTH) \
  X(Clear, CLEAR) \
  X(Enable, ENABLE) \
  X(Disable, DISABLE) \
  X(BlendFunc, BLENDFUNC) \
  X(DepthFunc, DEPTHFUNC) \
  X(DepthMask, DEPTHMASK) \
  X(CullFace, CULLFACE) \
  X(FrontFace, FRONTFACE) \
  X(PolygonOffset, POLYGONOFFSET) \
  X(PixelStorei, PIXELSTOREI) \
  X(ReadPixels, READPIXELS) \
  X(Finish, FINISH) \
  X(Flush, FLUSH) \
  X(GenFramebuffers, GENFRAMEBUFFERS) \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS) \
  X(BindFramebuffer, BINDFRAMEBUFFER) \
  X(FramebufferRenderbuffer, FRAMEBUFFERRENDERBUFFER) \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS) \
  X(BlitFramebuffer, BLITFRAMEBUFFER) \
  X(GenRenderbuffers, GENRENDERBUFFERS) \
  X(DeleteRenderbuffers, DELETERENDERBUFFERS) \
  X(BindRenderbuffer, BINDRENDERBUFFER) \
  X(RenderbufferStorage, RENDERBUFFERSTORAGE) \
  X(RenderbufferStorageMultisample, RENDERBUFFERSTORAGEMULTISAMPLE) \
  X(CreateShader, CREATESHADER) \
  X(ShaderSource, SHADERSOURCE) \
  X(CompileShader, COMPILESHADER) \
  X(GetShaderiv, GETSHADERIV) \
  X(GetShaderInfoLog, GETSHADERINFOLOG) \
  X(DeleteShader, DELETESHADER) \
  X(CreateProgram, CREATEPROGRAM) \
  X(AttachShader, ATTACHSHADER) \
  X(LinkProgram, LINKPROGRAM) \
  X(GetProgramiv, GETPROGRAMIV) \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG) \
  X(DeleteProgram, DELETEPROGRAM) \
  X(UseProgram, USEPROGRAM) \
  X(BindAttribLocation, BINDATTRIBLOCATION) \
  X(GetUniformLocation, GETUNIFORMLOCATION) \
  X(Uniform1i, UNIFORM1I) \
  X(Uniform1f, UNIFORM1F) \
  X(Uniform2f, UNIFORM2F) \
  X(Uniform3f, UNIFORM3F) \
  X(Uniform4f, UNIFORM4F) \
  X(UniformMatrix3fv, UNIFORMMATRIX3FV) \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV) \
  X(GenVertexArrays, GENVERTEXARRAYS) \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS) \
  X(BindVertexArray, BINDVERTEXARRAY) \
  X(GenBuffers, GENBUFFERS) \
  X(DeleteBuffers, DELETEBUFFERS) \
  X(BindBuffer, BINDBUFFER) \
  X(BufferData, BUFFERDATA) \
  X(BufferSubData, BUFFERSUBDATA) \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER) \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY) \
  X(DrawArrays, DRAWARRAYS) \
  X(DrawElements, DRAWELEMENTS) \
  X(GenTextures, GENTEXTURES) \
  X(DeleteTextures, DELETETEXTURES) \
  X(BindTexture, BINDTEXTURE) \
  X(ActiveTexture, ACTIVETEXTURE) \
  X(TexImage2D, TEXIMAGE2D) \
  X(TexSubImage2D, TEXSUBIMAGE2D) \
  X(TexParameteri, TEXPARAMETERI) \
  X(MapBufferRange, MAPBUFFERRANGE) \
  X(UnmapBuffer, UNMAPBUFFER)
// clang-format on

/// Function pointers for the GL entry points above, all non-null once loaded.
struct GlFunctions {
#define KINVIZ_GL_MEMBER(name, upper) PFNGL##upper##PROC name = nullptr;
  KINVIZ_GL_FUNCTIONS(KINVIZ_GL_MEMBER)
#undef KINVIZ_GL_MEMBER
};

/// Fills every member of `gl` through `load`; throws GlError naming the first missing function.
void loadGlFunctions(GlFunctions& gl, GlProcLoader load, const char* backend_name);

}  // namespace kinviz::render
