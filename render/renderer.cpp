// The offscreen renderer: the mesh drawn into a multisampled framebuffer object, resolved
// with a blit and read back through pixel-buffer objects, two frames in flight.
#include "render/context.h"
#include "render/render.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>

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
const char* kLighting = R"(
const vec3 kKey = vec3(-0.451, 0.551, 0.702), kFill = vec3(0.599, 0.050, 0.799),
           kRim = vec3(0.252, 0.453, -0.855);  // unit directions toward the lights
const vec3 kHalf = vec3(-0.244, 0.299, 0.922);  // normalize(kKey + viewer)
const mat3 kLightColour = mat3(vec3(0.95, 0.90, 0.84), vec3(0.30, 0.32, 0.36), vec3(0.40, 0.40, 0.40));
const vec3 kSky = vec3(0.20, 0.21, 0.23), kGround = vec3(0.10, 0.09, 0.08);
const float kWrap = 0.25;

// n: unit normal facing the viewer, albedo: linear colour, specular: (strength, shininess).
vec3 shade(vec3 n, vec3 albedo, vec2 specular) {
  vec3 nl = vec3(dot(n, kKey), dot(n, kFill), dot(n, kRim));
  vec3 diffuse = max((nl + kWrap) * (1.0 / (1.0 + kWrap)), 0.0);
  vec3 light = mix(kGround, kSky, 0.5 + 0.5 * n.y) + kLightColour * diffuse;
  float t = max(dot(n, kHalf), 0.0);
  float highlight = t / (specular.y - specular.y * t + t);
  return albedo * light + kLightColour[0] * (step(0.0, nl.x) * specular.x * highlight);
}
vec3 toDisplay(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }
)";

const char* kVertexInputs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in uint aMaterial;
uniform mat4 uView, uProjection;
uniform vec4 uMaterial[8];  // linear albedo, specular strength
uniform float uShininess[8];
)";

const char* kPhongVertex = R"(
out vec3 vNormal, vAlbedo;
out vec2 vSpecular;
void main() {
  vNormal = mat3(uView) * aNormal;
  vAlbedo = uMaterial[aMaterial].rgb;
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
  vColour = toDisplay(shade(n, uMaterial[aMaterial].rgb, specular));
  gl_Position = uProjection * (uView * vec4(aPosition, 1.0));
}
)";

const char* kGouraudFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); }
)";

// Material colours (display values) and Blinn-Phong specular (strength, shininess), in the order of
// face::Material: skin, lip (redder), teeth, cavity (dark, so the opening reads), sclera,
// iris, pupil, brow.
struct Surface {
  glm::vec3 colour;
  float specular, shininess;
};
constexpr std::array<Surface, face::kMaterialCount> kSurfaces{{
    {{0.87f, 0.68f, 0.58f}, 0.10f, 16.f},
    {{0.76f, 0.34f, 0.36f}, 0.25f, 32.f},
    {{0.94f, 0.92f, 0.85f}, 0.35f, 48.f},
    {{0.09f, 0.025f, 0.03f}, 0.00f, 1.f},
    {{0.95f, 0.94f, 0.92f}, 0.50f, 64.f},
    {{0.30f, 0.45f, 0.62f}, 0.50f, 64.f},
    {{0.03f, 0.03f, 0.04f}, 0.60f, 96.f},
    {{0.30f, 0.21f, 0.15f}, 0.03f, 8.f},
}};

// Closed surfaces seen from outside are drawn with back faces culled (half the work for
// the head); the mouth cavity and the teeth, seen from within or on both sides, are not.
bool twoSided(Material m) { return m == Material::Cavity || m == Material::Teeth; }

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

float linear(float display) { return display * display; }  // gamma 2, as the shaders

std::string glError(const char* what, GLenum code) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", code);
  return std::string("OpenGL: ") + what + " (error " + hex + ")";
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  std::vector<ViewCamera> cameras;
  std::unique_ptr<GlContext> context;
  const gl::Functions* gl = nullptr;

  GLuint program = 0;
  GLint uView = -1, uProjection = -1;
  GLuint drawFbo = 0, resolveFbo = 0;
  std::vector<GLuint> renderbuffers;

  // Buffers of one frame in flight; reused two frames later, after collect() read it.
  struct Slot {
    GLuint vao = 0, positions = 0, normals = 0, materials = 0, indices = 0, pixels = 0;
    std::size_t vertices = 0;
    std::vector<glm::uvec3> triangles;  // as given; uploaded in culling order
    std::size_t oneSided = 0;           // the first triangles uploaded, drawn back-face culled
    std::vector<Material> materialData;
  };
  std::array<Slot, 2> slots;
  int next = 0, inFlight = 0;
  std::vector<glm::vec3> normalScratch;

  explicit Impl(const RenderOptions& o) : options(o), cameras(viewCameras(o)) {
    context = createContext(o.backend);
    gl = &context->gl();
    buildProgram();
    buildFramebuffers();
    for (Slot& s : slots) buildSlot(s);
    check("setting up");
  }

  ~Impl() {
    context->makeCurrent();
    for (Slot& s : slots) {
      GLuint buffers[] = {s.positions, s.normals, s.materials, s.indices, s.pixels};
      gl->DeleteBuffers(5, buffers);
      gl->DeleteVertexArrays(1, &s.vao);
    }
    gl->DeleteFramebuffers(1, &drawFbo);
    if (resolveFbo != drawFbo) gl->DeleteFramebuffers(1, &resolveFbo);
    gl->DeleteRenderbuffers(GLsizei(renderbuffers.size()), renderbuffers.data());
    gl->DeleteProgram(program);
  }

  void check(const char* what) const {
    GLenum code = gl->GetError();
    if (code != GL_NO_ERROR) throw std::runtime_error(glError(what, code));
  }

  GLuint compile(GLenum type, const std::string& source) const {
    GLuint shader = gl->CreateShader(type);
    const char* text = source.c_str();
    gl->ShaderSource(shader, 1, &text, nullptr);
    gl->CompileShader(shader);
    GLint ok = 0;
    gl->GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl->GetShaderInfoLog(shader, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: shader does not compile: ") + log);
    }
    return shader;
  }

  void buildProgram() {
    bool phong = options.shading == Shading::Phong;
    std::string vertex = std::string(kVertexInputs) + kLighting + (phong ? kPhongVertex : kGouraudVertex);
    std::string fragment = phong ? std::string("#version 330 core\n") + kLighting + kPhongFragment
                                 : std::string(kGouraudFragment);
    GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
    program = gl->CreateProgram();
    gl->AttachShader(program, vs);
    gl->AttachShader(program, fs);
    gl->LinkProgram(program);
    gl->DeleteShader(vs);
    gl->DeleteShader(fs);
    GLint ok = 0;
    gl->GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl->GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: shaders do not link: ") + log);
    }
    gl->UseProgram(program);
    uView = gl->GetUniformLocation(program, "uView");
    uProjection = gl->GetUniformLocation(program, "uProjection");
    std::array<glm::vec4, face::kMaterialCount> material;
    std::array<float, face::kMaterialCount> shininess;
    for (int i = 0; i < face::kMaterialCount; ++i) {
      const Surface& s = kSurfaces[i];
      material[i] = {linear(s.colour.r), linear(s.colour.g), linear(s.colour.b), s.specular};
      shininess[i] = s.shininess;
    }
    gl->Uniform4fv(gl->GetUniformLocation(program, "uMaterial"), face::kMaterialCount,
                   glm::value_ptr(material[0]));
    gl->Uniform1fv(gl->GetUniformLocation(program, "uShininess"), face::kMaterialCount,
                   shininess.data());
  }

  GLuint renderbuffer(GLenum format, int samples) {
    GLuint rb = 0;
    gl->GenRenderbuffers(1, &rb);
    gl->BindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 1)
      gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, options.width, options.height);
    else
      gl->RenderbufferStorage(GL_RENDERBUFFER, format, options.width, options.height);
    renderbuffers.push_back(rb);
    return rb;
  }

  GLuint framebuffer(GLuint colour, GLuint depth) {
    GLuint fb = 0;
    gl->GenFramebuffers(1, &fb);
    gl->BindFramebuffer(GL_FRAMEBUFFER, fb);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    if (depth) gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL: the " + std::to_string(options.samples) +
                               "-sample framebuffer is not complete");
    return fb;
  }

  void buildFramebuffers() {
    int samples = options.samples;
    GLint maxSamples = 1;
    gl->GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples > maxSamples)
      throw std::runtime_error("OpenGL: " + std::to_string(samples) + " samples asked, " +
                               std::to_string(maxSamples) + " supported");
    drawFbo = framebuffer(renderbuffer(GL_RGBA8, samples), renderbuffer(GL_DEPTH_COMPONENT24, samples));
    resolveFbo = samples > 1 ? framebuffer(renderbuffer(GL_RGBA8, 1), 0) : drawFbo;
    gl->Enable(GL_DEPTH_TEST);
    gl->FrontFace(GL_CW);  // counter-clockwise from outside, seen through the y-flip
    gl->CullFace(GL_BACK);
    gl->DepthFunc(GL_LESS);
    if (samples > 1) gl->Enable(GL_MULTISAMPLE);
    gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
    const glm::vec3& bg = options.background;
    gl->ClearColor(bg.r, bg.g, bg.b, 1.f);
  }

  void buildSlot(Slot& s) {
    gl->GenVertexArrays(1, &s.vao);
    gl->BindVertexArray(s.vao);
    GLuint buffers[5];
    gl->GenBuffers(5, buffers);
    s.positions = buffers[0], s.normals = buffers[1], s.materials = buffers[2];
    s.indices = buffers[3], s.pixels = buffers[4];
    gl->BindBuffer(GL_ARRAY_BUFFER, s.positions);
    gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl->EnableVertexAttribArray(0);
    gl->BindBuffer(GL_ARRAY_BUFFER, s.normals);
    gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl->EnableVertexAttribArray(1);
    gl->BindBuffer(GL_ARRAY_BUFFER, s.materials);
    gl->VertexAttribIPointer(2, 1, GL_UNSIGNED_BYTE, 0, nullptr);
    gl->EnableVertexAttribArray(2);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.indices);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, s.pixels);
    gl->BufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(options.width) * options.height * 3, nullptr,
                   GL_STREAM_READ);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl->BindVertexArray(0);
  }

  // Uploads into a vertex buffer: in place when the size is unchanged.
  void upload(GLenum target, GLuint buffer, std::size_t bytes, std::size_t oldBytes, const void* data) {
    gl->BindBuffer(target, buffer);
    if (bytes == oldBytes)
      gl->BufferSubData(target, 0, GLsizeiptr(bytes), data);
    else
      gl->BufferData(target, GLsizeiptr(bytes), data, GL_STREAM_DRAW);
  }

  void uploadMesh(Slot& s, const face::TriangleMesh& mesh) {
    std::size_t n = mesh.positions.size();
    for (const glm::uvec3& t : mesh.triangles)
      if (t.x >= n || t.y >= n || t.z >= n)
        throw std::runtime_error("mesh: a triangle indexes a vertex that does not exist");
    if (!mesh.materials.empty() && mesh.materials.size() != n)
      throw std::runtime_error("mesh: material count differs from the vertex count");
    const std::vector<glm::vec3>* normals = &mesh.normals;
    if (mesh.normals.size() != n) {
      face::TriangleMesh copy{mesh.positions, {}, {}, mesh.triangles};
      face::computeNormals(copy);
      normalScratch = std::move(copy.normals);
      normals = &normalScratch;
    }
    gl->BindVertexArray(s.vao);
    upload(GL_ARRAY_BUFFER, s.positions, n * sizeof(glm::vec3), s.vertices * sizeof(glm::vec3),
           mesh.positions.data());
    upload(GL_ARRAY_BUFFER, s.normals, n * sizeof(glm::vec3), s.vertices * sizeof(glm::vec3),
           normals->data());
    bool materialsChanged = n != s.vertices || (mesh.materials.empty()
                                                    ? s.materialData != std::vector<Material>(n, Material::Skin)
                                                    : mesh.materials != s.materialData);
    if (materialsChanged) {
      s.materialData = mesh.materials.empty() ? std::vector<Material>(n, Material::Skin) : mesh.materials;
      upload(GL_ARRAY_BUFFER, s.materials, n, s.vertices, s.materialData.data());
    }
    if (materialsChanged || mesh.triangles != s.triangles) {
      std::size_t oldBytes = s.triangles.size() * sizeof(glm::uvec3);
      s.triangles = mesh.triangles;
      std::vector<glm::uvec3> ordered = cullingOrder(s.triangles, s.materialData, s.oneSided);
      upload(GL_ELEMENT_ARRAY_BUFFER, s.indices, ordered.size() * sizeof(glm::uvec3), oldBytes,
             ordered.data());
    }
    s.vertices = n;
  }

  void submit(const face::TriangleMesh& mesh) {
    context->makeCurrent();
    if (inFlight == int(slots.size())) throw std::logic_error("Renderer: collect() before submitting a third frame");
    Slot& s = slots[next];
    uploadMesh(s, mesh);
    gl->BindFramebuffer(GL_FRAMEBUFFER, drawFbo);
    gl->Viewport(0, 0, options.width, options.height);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl->UseProgram(program);
    // Rows are drawn top-down (y flipped) so the read-back image needs no flip.
    glm::mat4 flip = glm::scale(glm::mat4(1.f), glm::vec3(1.f, -1.f, 1.f));
    for (const ViewCamera& c : cameras) {
      gl->Viewport(c.x, c.y, c.width, c.height);
      glm::mat4 projection = flip * c.projection;
      gl->UniformMatrix4fv(uView, 1, GL_FALSE, glm::value_ptr(c.view));
      gl->UniformMatrix4fv(uProjection, 1, GL_FALSE, glm::value_ptr(projection));
      gl->Enable(GL_CULL_FACE);
      if (s.oneSided > 0) gl->DrawElements(GL_TRIANGLES, GLsizei(s.oneSided * 3), GL_UNSIGNED_INT, nullptr);
      gl->Disable(GL_CULL_FACE);
      if (s.triangles.size() > s.oneSided)
        gl->DrawElements(GL_TRIANGLES, GLsizei((s.triangles.size() - s.oneSided) * 3), GL_UNSIGNED_INT,
                         reinterpret_cast<const void*>(s.oneSided * sizeof(glm::uvec3)));
    }
    gl->BindVertexArray(0);
    if (resolveFbo != drawFbo) {
      gl->BindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo);
      gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
      gl->BlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, s.pixels);
    gl->ReadPixels(0, 0, options.width, options.height, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl->Flush();
    check("drawing");
    next = (next + 1) % int(slots.size());
    ++inFlight;
  }

  Image collect() {
    if (inFlight == 0) throw std::logic_error("Renderer: collect() with no frame submitted");
    context->makeCurrent();
    Slot& s = slots[(next - inFlight + int(slots.size())) % int(slots.size())];
    Image image;
    image.width = options.width, image.height = options.height;
    std::size_t bytes = std::size_t(options.width) * options.height * 3;
    image.rgb.resize(bytes);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, s.pixels);
    const void* data = gl->MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT);
    if (!data) {
      gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
      throw std::runtime_error(glError("cannot map the read-back buffer", gl->GetError()));
    }
    std::memcpy(image.rgb.data(), data, bytes);
    gl->UnmapBuffer(GL_PIXEL_PACK_BUFFER);
    gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    --inFlight;
    return image;
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

Image Renderer::render(const face::TriangleMesh& mesh) {
  if (impl_->inFlight > 0) throw std::logic_error("Renderer: render() with frames pending");
  impl_->submit(mesh);
  return impl_->collect();
}

void Renderer::submit(const face::TriangleMesh& mesh) { impl_->submit(mesh); }
Image Renderer::collect() { return impl_->collect(); }
int Renderer::pending() const { return impl_->inFlight; }
const RenderOptions& Renderer::options() const { return impl_->options; }
const std::string& Renderer::description() const { return impl_->context->description(); }

}  // namespace phonoscope::render
