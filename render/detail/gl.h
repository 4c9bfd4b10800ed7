// OpenGL 3.3 core entry points, loaded at run time from the context's own
// GetProcAddress (EGL or OSMesa), so the renderer links neither libGL nor libOSMesa and
// either back end can serve it. Internal to the render library.
#pragma once

#include <GL/glcorearb.h>

namespace phonoscope::render::gl {

// X(TYPE, Name): PFNGL<TYPE>PROC Name, loaded from "gl<Name>".
#define PHONOSCOPE_GL_FUNCTIONS(X)                                                     \
  X(GETSTRING, GetString)                                                             \
  X(GETERROR, GetError)                                                               \
  X(GETINTEGERV, GetIntegerv)                                                         \
  X(VIEWPORT, Viewport)                                                               \
  X(SCISSOR, Scissor)                                                                 \
  X(CLEARCOLOR, ClearColor)                                                           \
  X(CLEAR, Clear)                                                                     \
  X(ENABLE, Enable)                                                                   \
  X(DISABLE, Disable)                                                                 \
  X(DEPTHFUNC, DepthFunc)                                                             \
  X(FRONTFACE, FrontFace)                                                             \
  X(CULLFACE, CullFace)                                                               \
  X(PIXELSTOREI, PixelStorei)                                                         \
  X(READPIXELS, ReadPixels)                                                           \
  X(GENFRAMEBUFFERS, GenFramebuffers)                                                 \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                                           \
  X(BINDFRAMEBUFFER, BindFramebuffer)                                                 \
  X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)                                 \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)                                   \
  X(GENRENDERBUFFERS, GenRenderbuffers)                                               \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers)                                         \
  X(BINDRENDERBUFFER, BindRenderbuffer)                                               \
  X(RENDERBUFFERSTORAGE, RenderbufferStorage)                                         \
  X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample)                   \
  X(BLITFRAMEBUFFER, BlitFramebuffer)                                                 \
  X(GENVERTEXARRAYS, GenVertexArrays)                                                 \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                                           \
  X(BINDVERTEXARRAY, BindVertexArray)                                                 \
  X(GENBUFFERS, GenBuffers)                                                           \
  X(DELETEBUFFERS, DeleteBuffers)                                                     \
  X(BINDBUFFER, BindBuffer)                                                           \
  X(BUFFERDATA, BufferData)                                                           \
  X(BUFFERSUBDATA, BufferSubData)                                                     \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer)                                         \
  X(VERTEXATTRIBIPOINTER, VertexAttribIPointer)                                       \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                                 \
  X(CREATESHADER, CreateShader)                                                       \
  X(DELETESHADER, DeleteShader)                                                       \
  X(SHADERSOURCE, ShaderSource)                                                       \
  X(COMPILESHADER, CompileShader)                                                     \
  X(GETSHADERIV, GetShaderiv)                                                         \
  X(GETSHADERINFOLOG, GetShaderInfoLog)                                               \
  X(CREATEPROGRAM, CreateProgram)                                                     \
  X(DELETEPROGRAM, DeleteProgram)                                                     \
  X(ATTACHSHADER, AttachShader)                                                       \
  X(LINKPROGRAM, LinkProgram)                                                         \
  X(GETPROGRAMIV, GetProgramiv)                                                       \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog)                                             \
  X(USEPROGRAM, UseProgram)                                                           \
  X(GETUNIFORMLOCATION, GetUniformLocation)                                           \
  X(UNIFORMMATRIX4FV, UniformMatrix4fv)                                               \
  X(UNIFORM4FV, Uniform4fv)                                                           \
  X(UNIFORM1FV, Uniform1fv)                                                           \
  X(UNIFORM3FV, Uniform3fv)                                                           \
  X(UNIFORM1I, Uniform1i)                                                             \
  X(GENTEXTURES, GenTextures)                                                         \
  X(DELETETEXTURES, DeleteTextures)                                                   \
  X(BINDTEXTURE, BindTexture)                                                         \
  X(ACTIVETEXTURE, ActiveTexture)                                                     \
  X(TEXIMAGE2D, TexImage2D)                                                           \
  X(TEXPARAMETERI, TexParameteri)                                                     \
  X(GENERATEMIPMAP, GenerateMipmap)                                                   \
  X(DRAWELEMENTS, DrawElements)

struct Functions {
#define PHONOSCOPE_GL_MEMBER(type, name) PFNGL##type##PROC name = nullptr;
  PHONOSCOPE_GL_FUNCTIONS(PHONOSCOPE_GL_MEMBER)
#undef PHONOSCOPE_GL_MEMBER
};

using ProcLoader = void* (*)(const char* name);

// Loads every entry point; throws naming the first one missing.
Functions load(ProcLoader loader);

}  // namespace phonoscope::render::gl
