// The offscreen renderer: the mesh drawn into a multisampled framebuffer object, resolved
// with a blit and read back, redrawing only where the mesh changed since the last frame.
// llvmpipe finishes each frame before the resolve returns, so frames are drawn by "lanes":
// GL contexts on threads of their own, one frame each at a time, so that one lane's
// drawing fills the other's waits.
#include "render/detail/context.h"
#include "render/detail/own_look.h"
#include "render/render.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace phonoscope::render {
namespace {

using face::Material;

// Lighting in the camera's frame (+z toward the camera): soft three-point lighting, a
// warm key light high on the left, a cool dim fill on the right, a rim light from behind,
// and a sky/ground ambient. Diffuse is wrapped (Lambert with wrap w: (n.l + w)/(1 + w))
// for the soft look of skin; one Blinn-Phong highlight, from the key light, with
// Schlick's rational stand-in for the power (t / (s - s t + t) for t^s). The camera is
// far (1 m), so the direction to the viewer is taken as +z everywhere (the highlight
// moves by under 8 degrees across the head). Colours are shaded in linear light and
// written with gamma 2 (close to sRGB; a square root). These keep the per-fragment cost
// low on llvmpipe.
// The lights' directions and colour tint are uniforms (lightUniforms: RenderOptions::light
// turns and tints them).
const char* kLighting = R"(
uniform vec3 uKey, uFill, uRim;  // unit directions toward the lights
uniform vec3 uHalf;              // normalize(uKey + viewer)
uniform vec3 uLightTint;
const mat3 kLightColour = mat3(vec3(0.95, 0.90, 0.84), vec3(0.30, 0.32, 0.36), vec3(0.40, 0.40, 0.40));
const vec3 kSky = vec3(0.20, 0.21, 0.23), kGround = vec3(0.10, 0.09, 0.08);
const float kWrap = 0.25;

// n: unit normal facing the viewer, albedo: linear colour, specular: (strength, shininess).
vec3 shade(vec3 n, vec3 albedo, vec2 specular) {
  vec3 nl = vec3(dot(n, uKey), dot(n, uFill), dot(n, uRim));
  vec3 diffuse = max((nl + kWrap) * (1.0 / (1.0 + kWrap)), 0.0);
  vec3 light = mix(kGround, kSky, 0.5 + 0.5 * n.y) + uLightTint * (kLightColour * diffuse);
  float t = max(dot(n, uHalf), 0.0);
  float highlight = t / (specular.y - specular.y * t + t);
  return albedo * light + uLightTint * kLightColour[0] * (step(0.0, nl.x) * specular.x * highlight);
}
vec3 toDisplay(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }
)";

const char* kVertexInputs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in uint aMaterial;
uniform mat4 uView, uProjection;
uniform vec4 uMaterial[MATERIALS];  // linear albedo, specular strength
uniform float uShininess[MATERIALS];
uniform float uInMouth[MATERIALS];  // 1 for the parts inside the mouth, else 0

// Inside the mouth the light falls off with depth behind the lip line (the face frame's
// z = 0 plane, mm): full at the front teeth, a tenth by the molars and the throat, a
// stand-in for the occlusion of the lips and cheeks.
float mouthLight(uint material, float z) {
  return mix(1.0, clamp(1.0 + z / 28.0, 0.1, 1.0), uInMouth[material]);
}
)";

// The skin's tint (face/skin_tint.h: TriangleMesh::skin_tints, 1 where the mesh has none)
// multiplies the skin's linear albedo; other materials keep the palette's.
static_assert(int(Material::Skin) == 0, "kSkinTint tints material 0, skin");
const char* kSkinTint = R"(
layout(location = 3) in vec3 aTint;
vec3 skinTint() { return aMaterial == 0u ? aTint : vec3(1.0); }
)";

const char* kPhongVertex = R"(
out vec3 vNormal, vAlbedo;
out vec2 vSpecular;
void main() {
  vNormal = mat3(uView) * aNormal;
  vAlbedo = uMaterial[aMaterial].rgb * skinTint() * mouthLight(aMaterial, aPosition.z);
  vSpecular = vec2(uMaterial[aMaterial].a, uShininess[aMaterial]);
  gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
}
)";

const char* kPhongFragment = R"(
in vec3 vNormal, vAlbedo;
in vec2 vSpecular;
out vec4 fragColour;
void main() {
  vec3 n = normalize(vNormal);
  if (n.z < 0.0) n = -n;  // two-sided: the inside of the mouth is seen from within
  fragColour = vec4(toDisplay(shade(n, vAlbedo, vSpecular)), 1.0);
}
)";

const char* kGouraudVertex = R"(
out vec3 vColour;
void main() {
  vec3 n = normalize(mat3(uView) * aNormal);
  if (n.z < 0.0) n = -n;
  vec2 specular = vec2(uMaterial[aMaterial].a, uShininess[aMaterial]);
  vColour = toDisplay(shade(n, uMaterial[aMaterial].rgb * skinTint() * mouthLight(aMaterial, aPosition.z), specular));
  gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
}
)";

const char* kGouraudFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); }
)";

// A head's own look (render/detail/own_look.h), always shaded per fragment: the albedo is
// the palette's where the vertex colour's weight w is 0 and its colour times the surface's
// texture (sRGB-decoded and filtered by the GL, a white texel where there is none) where w
// is 1; lit as skin where it is its own.
static_assert(int(Material::Skin) == 0, "kOwnLookVertex lights its own colours as uMaterial[0], skin");
const char* kOwnLookVertex = R"(
layout(location = 3) in vec4 aColour;
layout(location = 4) in vec2 aUv;
out vec3 vNormal, vAlbedo;
out vec4 vColour;
out vec2 vSpecular, vUv;
void main() {
  float light = mouthLight(aMaterial, aPosition.z);
  vNormal = mat3(uView) * aNormal;
  vAlbedo = uMaterial[aMaterial].rgb * light;
  vColour = vec4(aColour.rgb * light, aColour.a);
  vSpecular = mix(vec2(uMaterial[aMaterial].a, uShininess[aMaterial]), vec2(uMaterial[0].a, uShininess[0]), aColour.a);
  vUv = aUv;
  gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
}
)";

const char* kOwnLookFragment = R"(
uniform sampler2D uTexture;
in vec3 vNormal, vAlbedo;
in vec4 vColour;
in vec2 vSpecular, vUv;
out vec4 fragColour;
void main() {
  vec3 n = normalize(vNormal);
  if (n.z < 0.0) n = -n;
  vec3 albedo = mix(vAlbedo, vColour.rgb * texture(uTexture, vUv).rgb, vColour.a);
  fragColour = vec4(toDisplay(shade(n, albedo, vSpecular)), 1.0);
}
)";

// The lights in the camera's frame: key, fill, rim (unit directions toward them) and the
// key's half vector with the viewer (+z), as authored.
constexpr glm::vec3 kKey{-0.451f, 0.551f, 0.702f}, kFill{0.599f, 0.050f, 0.799f}, kRim{0.252f, 0.453f, -0.855f};
constexpr glm::vec3 kHalf{-0.244f, 0.299f, 0.922f};

// The lights turned by `light` (about the camera's vertical axis, then its horizontal one)
// into uKey, uFill, uRim, uHalf (normalize(key + viewer) once turned) and uLightTint.
void setLightUniforms(const gl::Functions& gl, GLuint program, const Lighting& light) {
  const glm::mat4 turn = glm::rotate(glm::rotate(glm::mat4(1.f), glm::radians(light.azimuth_deg), {0.f, 1.f, 0.f}),
                                     -glm::radians(light.elevation_deg), {1.f, 0.f, 0.f});
  const bool turned = light.azimuth_deg != 0 || light.elevation_deg != 0;
  const auto turnedBy = [&](const glm::vec3& d) { return turned ? glm::vec3(turn * glm::vec4(d, 0.f)) : d; };
  const glm::vec3 key = turnedBy(kKey);
  const glm::vec3 half = turned ? glm::normalize(key + glm::vec3(0.f, 0.f, 1.f)) : kHalf;
  const std::pair<const char*, glm::vec3> uniforms[] = {
      {"uKey", key}, {"uFill", turnedBy(kFill)}, {"uRim", turnedBy(kRim)}, {"uHalf", half}, {"uLightTint", light.tint}};
  for (const auto& [name, value] : uniforms) gl.Uniform3fv(gl.GetUniformLocation(program, name), 1, glm::value_ptr(value));
}

// Closed surfaces seen from outside are drawn with back faces culled (half the work for
// the head, the teeth, the tongue); the two-sided materials (the mouth cavity and the gums,
// seen from within or on both sides) are not.
bool twoSided(Material m) { return face::materialLook(m).two_sided; }

// The triangles reordered: one-sided first (`oneSided` of them), then two-sided.
std::vector<glm::uvec3> cullingOrder(const std::vector<glm::uvec3>& triangles,
                                     const std::vector<Material>& materials, std::size_t& oneSided) {
  std::vector<glm::uvec3> ordered, rest;
  ordered.reserve(triangles.size());
  for (const glm::uvec3& t : triangles) {
    bool two = twoSided(materials[t.x]) || twoSided(materials[t.y]) || twoSided(materials[t.z]);
    (two ? rest : ordered).push_back(t);
  }
  oneSided = ordered.size();
  ordered.insert(ordered.end(), rest.begin(), rest.end());
  return ordered;
}

// The inverse of the shaders' toDisplay (c -> sqrt(c), gamma 2): a material's authored
// display value comes back out unchanged where the light is 1. This is the pair of that
// gamma-2 output, not the sRGB decoding (face::linearRgb).
float undoDisplayGamma(float display) { return display * display; }

std::string glError(const char* what, GLenum code) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", code);
  return std::string("OpenGL: ") + what + " (error " + hex + ")";
}

// One GL context with its framebuffers and mesh buffers; draws synchronously. Lives and
// is used on one thread (its lane's).
class Canvas {
 public:
  explicit Canvas(const RenderOptions& o) : options_(o), cameras_(viewCameras(o)) {
    context_ = createContext(o.backend);
    gl_ = &context_->gl();
    buildProgram();
    buildFramebuffers();
    buildBuffers();
    check("setting up");
  }

  ~Canvas() {
    GLuint buffers[] = {positions_, normals_, materials_, indices_, tints_};
    gl_->DeleteBuffers(5, buffers);
    gl_->DeleteVertexArrays(1, &vao_);
    if (own_) {
      gl_->DeleteBuffers(GLsizei(own_->buffers.size()), own_->buffers.data());
      gl_->DeleteVertexArrays(1, &own_->vao);
      deleteTextures();
      gl_->DeleteTextures(1, &own_->white);
      gl_->DeleteProgram(own_->program);
    }
    gl_->DeleteFramebuffers(1, &drawFbo_);
    if (resolveFbo_ != drawFbo_) gl_->DeleteFramebuffers(1, &resolveFbo_);
    gl_->DeleteRenderbuffers(GLsizei(renderbuffers_.size()), renderbuffers_.data());
    gl_->DeleteProgram(program_);
  }

  const std::string& description() const { return context_->description(); }

  // llvmpipe's cost lies in each triangle's set-up and in the multisampled pixels, and a
  // talking face moves only around the mouth. So a canvas keeps its last frame and redraws
  // only the box, per camera, that the triangles touching changed vertices cover before
  // and after the change (scissored: triangles outside it are rejected before set-up).
  // Outside the box the geometry is what was drawn there already, so the pixels are those
  // a full redraw gives. New triangles or materials redraw everything.
  // A mesh with a look of its own (render/detail/own_look.h) is drawn by its own program
  // and vertex buffers; switching between the two redraws everything.
  Image draw(const face::TriangleMesh& mesh) {
    const bool own = hasOwnLook(mesh);
    const bool reshaped = (own ? uploadOwnLook(mesh) : upload(mesh)) || own != drewOwnLook_;
    drewOwnLook_ = own;
    const bool full = reshaped || last_.rgb.empty();
    std::vector<glm::ivec4> boxes;
    for (const ViewCamera& c : cameras_) boxes.push_back({c.x, c.y, c.width, c.height});
    if (!full) boxes = changedBoxes(mesh);
    lastPositions_ = mesh.positions;
    lastNormals_ = normalsOf(mesh);
    if (full) {
      last_.width = options_.width, last_.height = options_.height;
      last_.rgb.assign(std::size_t(options_.width) * options_.height * 3, 0);
    }
    drawCameras(boxes, full, own);
    if (full) boxes = {{0, 0, options_.width, options_.height}};  // the parts no camera covers too
    if (resolveFbo_ != drawFbo_) {
      gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
      gl_->BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
      for (const glm::ivec4& b : boxes)
        if (b.z > 0 && b.w > 0)
          gl_->BlitFramebuffer(b.x, b.y, b.x + b.z, b.y + b.w, b.x, b.y, b.x + b.z, b.y + b.w,
                               GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    // Only the redrawn boxes are read, into the kept frame (rows of the full width).
    gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
    for (const glm::ivec4& b : boxes)
      if (b.z > 0 && b.w > 0)
        gl_->ReadPixels(b.x, b.y, b.z, b.w, GL_RGB, GL_UNSIGNED_BYTE, last_.pixel(b.x, b.y));
    check("drawing");
    return last_;
  }

 private:

  // Draws the mesh uploaded last into each camera's box of `boxes` (all of it when `full`),
  // by the face's program or, for a look of its own, its own.
  void drawCameras(const std::vector<glm::ivec4>& boxes, bool full, bool own) {
    gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    if (full) gl_->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_->UseProgram(own ? own_->program : program_);
    gl_->BindVertexArray(own ? own_->vao : vao_);
    const GLint uView = own ? own_->uView : uView_, uProjection = own ? own_->uProjection : uProjection_;
    gl_->Enable(GL_SCISSOR_TEST);
    // Rows are drawn top-down (y flipped) so the read-back image needs no flip.
    glm::mat4 flip = glm::scale(glm::mat4(1.f), glm::vec3(1.f, -1.f, 1.f));
    for (std::size_t k = 0; k < cameras_.size(); ++k) {
      const ViewCamera& c = cameras_[k];
      const glm::ivec4& b = boxes[k];
      if (b.z <= 0 || b.w <= 0) continue;
      gl_->Scissor(b.x, b.y, b.z, b.w);
      if (!full) gl_->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl_->Viewport(c.x, c.y, c.width, c.height);
      glm::mat4 projection = flip * c.projection;
      gl_->UniformMatrix4fv(uView, 1, GL_FALSE, glm::value_ptr(c.view));
      gl_->UniformMatrix4fv(uProjection, 1, GL_FALSE, glm::value_ptr(projection));
      if (own) {
        drawOwnLook();
        continue;
      }
      gl_->Enable(GL_CULL_FACE);
      if (oneSided_ > 0) gl_->DrawElements(GL_TRIANGLES, GLsizei(oneSided_ * 3), GL_UNSIGNED_INT, nullptr);
      gl_->Disable(GL_CULL_FACE);
      if (triangles_.size() > oneSided_)
        gl_->DrawElements(GL_TRIANGLES, GLsizei((triangles_.size() - oneSided_) * 3), GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(oneSided_ * sizeof(glm::uvec3)));
    }
    gl_->Disable(GL_SCISSOR_TEST);
    gl_->BindVertexArray(0);
  }
  // Per camera, the pixel box (x, y, width, height; rows from the top, as drawn) covered by
  // the triangles with a vertex whose position or normal changed since the last frame, at
  // their old and new places, a pixel wider each side; empty when nothing changed.
  std::vector<glm::ivec4> changedBoxes(const face::TriangleMesh& mesh) const {
    const std::vector<glm::vec3>& positions = mesh.positions;
    const std::vector<glm::vec3>& normals = normalsOf(mesh);
    std::vector<char> changed(positions.size()), touched(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
      changed[i] = positions[i] != lastPositions_[i] || normals[i] != lastNormals_[i];
    bool any = false;
    for (const glm::uvec3& t : mesh.triangles)  // those last drawn: a change of triangles redraws everything
      if (changed[t.x] || changed[t.y] || changed[t.z]) touched[t.x] = touched[t.y] = touched[t.z] = any = true;
    std::vector<glm::ivec4> boxes;
    for (const ViewCamera& c : cameras_) {
      if (!any) {
        boxes.push_back({c.x, c.y, 0, 0});
        continue;
      }
      const glm::mat4 toClip = c.projection * c.view;
      glm::vec2 lo(1e9f), hi(-1e9f);
      for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!touched[i]) continue;
        for (const glm::vec3& p : {positions[i], lastPositions_[i]}) {
          const glm::vec4 clip = toClip * glm::vec4(p, 1.f);
          const glm::vec2 ndc = glm::vec2(clip) / clip.w;
          lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
        }
      }
      // NDC to pixels; the y-flip puts NDC +1 at the viewport's first row.
      const int x0 = std::max(c.x, c.x + int(std::floor((lo.x * 0.5f + 0.5f) * c.width)) - 1);
      const int x1 = std::min(c.x + c.width, c.x + int(std::ceil((hi.x * 0.5f + 0.5f) * c.width)) + 1);
      const int y0 = std::max(c.y, c.y + int(std::floor((0.5f - hi.y * 0.5f) * c.height)) - 1);
      const int y1 = std::min(c.y + c.height, c.y + int(std::ceil((0.5f - lo.y * 0.5f) * c.height)) + 1);
      boxes.push_back(x1 > x0 && y1 > y0 ? glm::ivec4(x0, y0, x1 - x0, y1 - y0) : glm::ivec4(c.x, c.y, 0, 0));
    }
    return boxes;
  }

  void check(const char* what) const {
    GLenum code = gl_->GetError();
    if (code != GL_NO_ERROR) throw std::runtime_error(glError(what, code));
  }

  GLuint compile(GLenum type, const std::string& source) const {
    GLuint shader = gl_->CreateShader(type);
    const char* text = source.c_str();
    gl_->ShaderSource(shader, 1, &text, nullptr);
    gl_->CompileShader(shader);
    GLint ok = 0;
    gl_->GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl_->GetShaderInfoLog(shader, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: shader does not compile: ") + log);
    }
    return shader;
  }

  // The vertex shader's inputs with the material count defined.
  static std::string vertexInputs() {
    std::string inputs = kVertexInputs;
    inputs.replace(inputs.find('\n') + 1, 0, "#define MATERIALS " + std::to_string(face::kMaterialCount) + "\n");
    return inputs;
  }

  // Compiles and links a program, and sets its material and light uniforms.
  GLuint link(const std::string& vertex, const std::string& fragment) const {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
    GLuint program = gl_->CreateProgram();
    gl_->AttachShader(program, vs);
    gl_->AttachShader(program, fs);
    gl_->LinkProgram(program);
    gl_->DeleteShader(vs);
    gl_->DeleteShader(fs);
    GLint ok = 0;
    gl_->GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl_->GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: shaders do not link: ") + log);
    }
    gl_->UseProgram(program);
    setMaterialUniforms(program);
    return program;
  }

  void buildProgram() {
    bool phong = options_.shading == Shading::Phong;
    std::string vertex = vertexInputs() + kLighting + kSkinTint + (phong ? kPhongVertex : kGouraudVertex);
    std::string fragment = phong ? std::string("#version 330 core\n") + kLighting + kPhongFragment
                                 : std::string(kGouraudFragment);
    program_ = link(vertex, fragment);
    uView_ = gl_->GetUniformLocation(program_, "uView");
    uProjection_ = gl_->GetUniformLocation(program_, "uProjection");
  }

  void setMaterialUniforms(GLuint program) const {
    std::array<glm::vec4, face::kMaterialCount> material;
    std::array<float, face::kMaterialCount> shininess, inMouth;
    for (int i = 0; i < face::kMaterialCount; ++i) {
      const face::MaterialLook& look = face::materialLook(static_cast<Material>(i));
      const glm::vec3& colour = options_.palette[i];
      material[i] = {undoDisplayGamma(colour.r), undoDisplayGamma(colour.g), undoDisplayGamma(colour.b), look.specular};
      shininess[i] = look.shininess;
      inMouth[i] = look.in_mouth ? 1.f : 0.f;
    }
    gl_->Uniform4fv(gl_->GetUniformLocation(program, "uMaterial"), face::kMaterialCount,
                    glm::value_ptr(material[0]));
    gl_->Uniform1fv(gl_->GetUniformLocation(program, "uShininess"), face::kMaterialCount,
                    shininess.data());
    setLightUniforms(*gl_, program, options_.light);
    gl_->Uniform1fv(gl_->GetUniformLocation(program, "uInMouth"), face::kMaterialCount, inMouth.data());
  }

  GLuint renderbuffer(GLenum format, int samples) {
    GLuint rb = 0;
    gl_->GenRenderbuffers(1, &rb);
    gl_->BindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 1)
      gl_->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, options_.width, options_.height);
    else
      gl_->RenderbufferStorage(GL_RENDERBUFFER, format, options_.width, options_.height);
    renderbuffers_.push_back(rb);
    return rb;
  }

  GLuint framebuffer(GLuint colour, GLuint depth) {
    GLuint fb = 0;
    gl_->GenFramebuffers(1, &fb);
    gl_->BindFramebuffer(GL_FRAMEBUFFER, fb);
    gl_->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    if (depth) gl_->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl_->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL: the " + std::to_string(options_.samples) +
                               "-sample framebuffer is not complete");
    return fb;
  }

  void buildFramebuffers() {
    int samples = options_.samples;
    GLint maxSamples = 1;
    gl_->GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples > maxSamples)
      throw std::runtime_error("OpenGL: " + std::to_string(samples) + " samples asked, " +
                               std::to_string(maxSamples) + " supported");
    drawFbo_ = framebuffer(renderbuffer(GL_RGBA8, samples), renderbuffer(GL_DEPTH_COMPONENT24, samples));
    resolveFbo_ = samples > 1 ? framebuffer(renderbuffer(GL_RGBA8, 1), 0) : drawFbo_;
    gl_->Enable(GL_DEPTH_TEST);
    gl_->DepthFunc(GL_LESS);
    gl_->FrontFace(GL_CW);  // counter-clockwise from outside, seen through the y-flip
    gl_->CullFace(GL_BACK);
    if (samples > 1) gl_->Enable(GL_MULTISAMPLE);
    gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_->PixelStorei(GL_PACK_ROW_LENGTH, options_.width);  // boxes are read into full-width rows
    const glm::vec3& bg = options_.background;
    gl_->ClearColor(bg.r, bg.g, bg.b, 1.f);
  }

  void buildBuffers() {
    gl_->GenVertexArrays(1, &vao_);
    gl_->BindVertexArray(vao_);
    GLuint buffers[5];
    gl_->GenBuffers(5, buffers);
    positions_ = buffers[0], normals_ = buffers[1], materials_ = buffers[2], indices_ = buffers[3], tints_ = buffers[4];
    gl_->BindBuffer(GL_ARRAY_BUFFER, positions_);
    gl_->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_->EnableVertexAttribArray(0);
    gl_->BindBuffer(GL_ARRAY_BUFFER, normals_);
    gl_->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_->EnableVertexAttribArray(1);
    gl_->BindBuffer(GL_ARRAY_BUFFER, materials_);
    gl_->VertexAttribIPointer(2, 1, GL_UNSIGNED_BYTE, 0, nullptr);
    gl_->EnableVertexAttribArray(2);
    gl_->BindBuffer(GL_ARRAY_BUFFER, tints_);
    gl_->VertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_->EnableVertexAttribArray(3);
    gl_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    gl_->BindVertexArray(0);
  }

  // Uploads into a buffer of the bound vertex array: in place when the size is unchanged.
  void fill(GLenum target, GLuint buffer, std::size_t bytes, std::size_t oldBytes, const void* data) {
    gl_->BindBuffer(target, buffer);
    if (bytes == oldBytes)
      gl_->BufferSubData(target, 0, GLsizeiptr(bytes), data);
    else
      gl_->BufferData(target, GLsizeiptr(bytes), data, GL_STREAM_DRAW);
  }

  // Positions and normals every frame; materials, skin tints and triangles only when they
  // change. True when those changed (or the vertex count did).
  bool upload(const face::TriangleMesh& mesh) {
    std::size_t n = mesh.positions.size();
    const std::vector<glm::vec3>* normals = &normalsFor(mesh);
    gl_->BindVertexArray(vao_);
    fill(GL_ARRAY_BUFFER, positions_, n * sizeof(glm::vec3), vertices_ * sizeof(glm::vec3), mesh.positions.data());
    fill(GL_ARRAY_BUFFER, normals_, n * sizeof(glm::vec3), vertices_ * sizeof(glm::vec3), normals->data());
    bool materialsChanged = n != vertices_ || (mesh.materials.empty()
                                                   ? materialData_ != std::vector<Material>(n, Material::Skin)
                                                   : mesh.materials != materialData_);
    if (materialsChanged) {
      materialData_ = mesh.materials.empty() ? std::vector<Material>(n, Material::Skin) : mesh.materials;
      fill(GL_ARRAY_BUFFER, materials_, n, vertices_, materialData_.data());
    }
    const bool reshaped = materialsChanged || mesh.triangles != triangles_;
    if (reshaped) {
      std::size_t oldBytes = triangles_.size() * sizeof(glm::uvec3);
      triangles_ = mesh.triangles;
      std::vector<glm::uvec3> ordered = cullingOrder(triangles_, materialData_, oneSided_);
      fill(GL_ELEMENT_ARRAY_BUFFER, indices_, ordered.size() * sizeof(glm::uvec3), oldBytes, ordered.data());
    }
    const bool tintsChanged = uploadTints(mesh);
    vertices_ = n;
    return reshaped || tintsChanged;
  }

  // The skin tints (1 where the mesh has none) when they or the vertex count changed; true
  // then. Called before upload counts the new vertices.
  bool uploadTints(const face::TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    if (n == vertices_ && mesh.skin_tints == tintData_) return false;
    tintData_ = mesh.skin_tints;
    const std::vector<glm::vec3> ones(tintData_.empty() ? n : 0, glm::vec3(1.f));
    const std::vector<glm::vec3>& tints = tintData_.empty() ? ones : tintData_;
    fill(GL_ARRAY_BUFFER, tints_, n * sizeof(glm::vec3), vertices_ * sizeof(glm::vec3), tints.data());
    return true;
  }

  // The normals uploaded for `mesh`: its own, or those computed for it (normalsFor
  // computes them).
  const std::vector<glm::vec3>& normalsOf(const face::TriangleMesh& mesh) const {
    return mesh.normals.size() == mesh.positions.size() ? mesh.normals : normalScratch_;
  }
  const std::vector<glm::vec3>& normalsFor(const face::TriangleMesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size()) {
      face::TriangleMesh copy;
      copy.positions = mesh.positions, copy.triangles = mesh.triangles;
      face::computeNormals(copy);
      normalScratch_ = std::move(copy.normals);
    }
    return normalsOf(mesh);
  }

  // The own-look path's GL objects, made at its first mesh: its program, vertex array
  // (buffers: positions, normals, materials, colours, UVs, indices), a texture per surface
  // material with an image (0 for none) and a white one for the rest.
  struct OwnLook {
    GLuint program = 0, vao = 0, white = 0;
    GLint uView = -1, uProjection = -1;
    std::array<GLuint, 6> buffers{};
    std::vector<GLuint> textures;
    face::TriangleMesh key;  // the look drawn (sameLook), its normals dropped
    OwnLookVertices vertices;
    std::size_t uploaded = 0;  // GPU vertices in the position and normal buffers
    std::vector<glm::vec3> positions, normals;  // gathered per frame
  };

  void buildOwnLook() {
    own_ = std::make_unique<OwnLook>();
    OwnLook& o = *own_;
    o.program = link(vertexInputs() + kLighting + kOwnLookVertex, std::string("#version 330 core\n") + kLighting + kOwnLookFragment);
    o.uView = gl_->GetUniformLocation(o.program, "uView");
    o.uProjection = gl_->GetUniformLocation(o.program, "uProjection");
    gl_->Uniform1i(gl_->GetUniformLocation(o.program, "uTexture"), 0);
    gl_->GenVertexArrays(1, &o.vao);
    gl_->BindVertexArray(o.vao);
    gl_->GenBuffers(GLsizei(o.buffers.size()), o.buffers.data());
    const GLint sizes[] = {3, 3, 1, 4, 2};
    for (GLuint a = 0; a < 5; ++a) {
      gl_->BindBuffer(GL_ARRAY_BUFFER, o.buffers[a]);
      if (a == 2) gl_->VertexAttribIPointer(a, 1, GL_UNSIGNED_BYTE, 0, nullptr);
      else gl_->VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, 0, nullptr);
      gl_->EnableVertexAttribArray(a);
    }
    gl_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, o.buffers[5]);
    gl_->BindVertexArray(0);
    const std::uint8_t white[3] = {255, 255, 255};
    o.white = texture(1, 1, white);
  }

  // An sRGB texture with mipmaps, filtered linearly (trilinear), repeating.
  GLuint texture(int width, int height, const std::uint8_t* rgb) {
    GLuint t = 0;
    gl_->GenTextures(1, &t);
    gl_->ActiveTexture(GL_TEXTURE0);
    gl_->BindTexture(GL_TEXTURE_2D, t);
    gl_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    gl_->GenerateMipmap(GL_TEXTURE_2D);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    check("making a texture");
    return t;
  }

  void deleteTextures() {
    for (GLuint t : own_->textures)
      if (t) gl_->DeleteTextures(1, &t);
    own_->textures.clear();
  }

  // The surface materials' images decoded into textures (rows from the top: v down, as
  // face/mesh.h's UVs are).
  void buildTextures(const face::TriangleMesh& mesh) {
    deleteTextures();
    GLint largest = 0;
    gl_->GetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
    for (const face::SurfaceMaterial& s : mesh.surface_materials) {
      if (!s.image) {
        own_->textures.push_back(0);
        continue;
      }
      const Image image = image::decodeTextureFile(*s.image, "the texture of surface material '" + s.name + "'");
      if (image.width > largest || image.height > largest)
        throw std::runtime_error("OpenGL: the texture of surface material '" + s.name + "' is larger than " +
                                 std::to_string(largest) + " pixels a side");
      own_->textures.push_back(texture(image.width, image.height, image.rgb.data()));
    }
  }

  // The own-look buffers: rebuilt when the look changes, else only the gathered positions
  // and normals. True when rebuilt.
  bool uploadOwnLook(const face::TriangleMesh& mesh) {
    const std::vector<glm::vec3>& normals = normalsFor(mesh);
    if (!own_) buildOwnLook();
    OwnLook& o = *own_;
    const bool reshaped = !sameLook(o.key, mesh);
    gl_->BindVertexArray(o.vao);
    if (reshaped) {
      o.key = mesh, o.key.normals.clear();
      o.vertices = ownLookVertices(mesh, twoSided);
      const OwnLookVertices& v = o.vertices;
      const auto upload = [&](int k, std::size_t bytes, const void* data) {
        gl_->BindBuffer(k == 5 ? GL_ELEMENT_ARRAY_BUFFER : GL_ARRAY_BUFFER, o.buffers[k]);
        gl_->BufferData(k == 5 ? GL_ELEMENT_ARRAY_BUFFER : GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
      };
      upload(2, v.materials.size(), v.materials.data());
      upload(3, v.colours.size() * sizeof(glm::vec4), v.colours.data());
      upload(4, v.uvs.size() * sizeof(glm::vec2), v.uvs.data());
      upload(5, v.triangles.size() * sizeof(glm::uvec3), v.triangles.data());
      buildTextures(mesh);
    }
    const std::vector<unsigned>& source = o.vertices.source;
    o.positions.resize(source.size()), o.normals.resize(source.size());
    for (std::size_t k = 0; k < source.size(); ++k) o.positions[k] = mesh.positions[source[k]], o.normals[k] = normals[source[k]];
    const std::size_t bytes = source.size() * sizeof(glm::vec3), old = reshaped ? 0 : o.uploaded * sizeof(glm::vec3);
    fill(GL_ARRAY_BUFFER, o.buffers[0], bytes, old, o.positions.data());
    fill(GL_ARRAY_BUFFER, o.buffers[1], bytes, old, o.normals.data());
    o.uploaded = source.size();
    return reshaped;
  }

  // The own-look runs, each with its culling and texture.
  void drawOwnLook() {
    gl_->ActiveTexture(GL_TEXTURE0);
    for (const LookRun& run : own_->vertices.runs) {
      const GLuint t = run.surface >= 0 ? own_->textures[run.surface] : 0;
      gl_->BindTexture(GL_TEXTURE_2D, t ? t : own_->white);
      if (run.culled) gl_->Enable(GL_CULL_FACE);
      else gl_->Disable(GL_CULL_FACE);
      gl_->DrawElements(GL_TRIANGLES, GLsizei(run.count * 3), GL_UNSIGNED_INT,
                        reinterpret_cast<const void*>(run.first * sizeof(glm::uvec3)));
    }
  }

  RenderOptions options_;
  std::vector<ViewCamera> cameras_;
  std::unique_ptr<GlContext> context_;
  const gl::Functions* gl_ = nullptr;
  GLuint program_ = 0;
  GLint uView_ = -1, uProjection_ = -1;
  GLuint drawFbo_ = 0, resolveFbo_ = 0;
  std::vector<GLuint> renderbuffers_;
  GLuint vao_ = 0, positions_ = 0, normals_ = 0, materials_ = 0, indices_ = 0, tints_ = 0;
  std::size_t vertices_ = 0;
  std::vector<glm::uvec3> triangles_;  // as given; uploaded in culling order
  std::size_t oneSided_ = 0;           // the first triangles uploaded, drawn back-face culled
  std::vector<Material> materialData_;
  std::vector<glm::vec3> tintData_;  // the mesh's skin_tints uploaded last (empty: ones)
  std::vector<glm::vec3> normalScratch_;
  std::vector<glm::vec3> lastPositions_, lastNormals_;  // of the last frame drawn
  std::unique_ptr<OwnLook> own_;
  bool drewOwnLook_ = false;  // the last frame drawn was drawn by the own-look path
  Image last_;
};

void checkMesh(const face::TriangleMesh& mesh) {
  std::size_t n = mesh.positions.size();
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n)
      throw std::runtime_error("mesh: a triangle indexes a vertex that does not exist");
  if (!mesh.materials.empty() && mesh.materials.size() != n)
    throw std::runtime_error("mesh: material count differs from the vertex count");
  if (!mesh.skin_tints.empty() && mesh.skin_tints.size() != n)
    throw std::runtime_error("mesh: skin tint count differs from the vertex count");
}

// A thread with its own canvas, drawing the meshes handed to it in order.
class Lane {
 public:
  static constexpr std::size_t kDepth = 2;  // frames a lane may hold (queued or done)

  explicit Lane(const RenderOptions& options) {
    thread_ = std::thread([this, options] { run(options); });
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return started_; });
    if (failure_) {
      lock.unlock();
      thread_.join();
      std::rethrow_exception(failure_);
    }
  }

  ~Lane() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

  const std::string& description() const { return description_; }

  void submit(const face::TriangleMesh& mesh) {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(mesh);
    changed_.notify_all();
  }

  // The oldest frame handed in, once drawn; rethrows a drawing failure.
  Image collect() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !results_.empty(); });
    Result r = std::move(results_.front());
    results_.pop_front();
    if (r.failure) std::rethrow_exception(r.failure);
    return std::move(r.image);
  }

 private:
  struct Result {
    Image image;
    std::exception_ptr failure;
  };

  void run(const RenderOptions& options) {
    std::unique_ptr<Canvas> canvas;
    try {
      canvas = std::make_unique<Canvas>(options);
      description_ = canvas->description();
    } catch (...) {
      failure_ = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      started_ = true;
    }
    changed_.notify_all();
    if (!canvas) return;
    for (;;) {
      face::TriangleMesh mesh;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (stopping_) return;
        mesh = std::move(jobs_.front());
      }
      Result r;
      try {
        r.image = canvas->draw(mesh);
      } catch (...) {
        r.failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.pop_front();
      results_.push_back(std::move(r));
      changed_.notify_all();
    }
  }

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<face::TriangleMesh> jobs_;
  std::deque<Result> results_;
  bool started_ = false, stopping_ = false;
  std::exception_ptr failure_;
  std::string description_;
};

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  std::vector<std::unique_ptr<Lane>> lanes;
  std::size_t submitted = 0, collected = 0;  // frame k goes to lane k % lanes
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  impl_->options = options;
  for (int i = 0; i < options.threads; ++i) impl_->lanes.push_back(std::make_unique<Lane>(options));
}

Renderer::~Renderer() = default;

Image Renderer::render(const face::TriangleMesh& mesh) {
  if (pending() > 0) throw std::logic_error("Renderer: render() with frames pending");
  submit(mesh);
  return collect();
}

void Renderer::submit(const face::TriangleMesh& mesh) {
  if (pending() == capacity()) throw std::logic_error("Renderer: collect() before submitting more");
  checkMesh(mesh);
  Impl& i = *impl_;
  i.lanes[i.submitted % i.lanes.size()]->submit(mesh);
  ++i.submitted;
}

Image Renderer::collect() {
  Impl& i = *impl_;
  if (pending() == 0) throw std::logic_error("Renderer: collect() with no frame submitted");
  Lane& lane = *i.lanes[i.collected % i.lanes.size()];
  ++i.collected;
  return lane.collect();
}

int Renderer::pending() const { return int(impl_->submitted - impl_->collected); }
int Renderer::capacity() const { return int(impl_->lanes.size() * Lane::kDepth); }
const RenderOptions& Renderer::options() const { return impl_->options; }
const std::string& Renderer::description() const { return impl_->lanes.front()->description(); }

}  // namespace phonoscope::render
