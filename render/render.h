// Rendering the face for animators and lip-reading teachers: shaded frames drawn offscreen
// with OpenGL 3.3 core (EGL on Mesa's surfaceless platform, llvmpipe when there is no GPU;
// OSMesa as the fallback), with no window and no display. Stills go to PNG; clips go
// through the ffmpeg program (H.264 with the sound as AAC) or to numbered PNG frames, a
// caption burned in when asked.
// Coordinates are the face frame of face/mesh.h (mm, mouth centre at the origin, +x the
// face's left, +y up, +z toward a frontal camera).
#pragma once

#include "face/mesh.h"
#include "face/pose.h"
#include "image/image.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::render {

// front; side (the face's left profile, lateral); three-quarter; split (front and side
// next to each other, as the thesis' mirror set-up recorded them); mouth (lips close-up).
enum class View { Front, Side, ThreeQuarter, Split, Mouth };
View parseView(const std::string& name);  // throws listing the view names
const char* viewName(View view);
const std::vector<std::string>& viewNames();

enum class Shading { Phong, Gouraud };  // per-fragment or per-vertex lighting (thesis used both)
enum class Backend { Auto, Egl, OSMesa };  // Auto: EGL surfaceless, else OSMesa

// The largest image the renderer draws: 8192 pixels a side.
inline constexpr int kMaxRenderSide = 8192;

// Where the camera stands against each view's own: turned about the framed box's centre
// (azimuth toward the face's left, elevation up; each within +-30 degrees) and at this
// times the view's distance (0.5..2; the field of view stays, so the face is seen
// 1/distance_scale as large). render/variation.h draws one.
struct CameraOffset {
  float azimuth_deg = 0, elevation_deg = 0, distance_scale = 1;
};

// The renderer's lights (render/renderer.cpp) turned together about the camera's vertical
// axis (azimuth, toward the image's right) and horizontal axis (elevation, up), each within
// +-60 degrees, and their colour multiplied by `tint` (each component 0..2; the ambient
// stays). render/variation.h draws one.
struct Lighting {
  float azimuth_deg = 0, elevation_deg = 0;
  glm::vec3 tint{1.f, 1.f, 1.f};
};

struct RenderOptions {
  int width = 640, height = 480;              // pixels, 1..kMaxRenderSide each
  View view = View::Front;
  Shading shading = Shading::Phong;
  int samples = 4;                            // multisample anti-aliasing: 1 (off), 2, 4 or 8
  glm::vec3 background{0.78f, 0.80f, 0.83f};  // RGB in 0..1
  Backend backend = Backend::Auto;
  face::Palette palette = face::materialPalette();  // each material's colour (face/identity.h tints it)
  CameraOffset camera;
  Lighting light;
  int threads = 2;  // GL contexts drawing frames in parallel, each on a thread of its own
                    // (llvmpipe waits for each frame's resolve; a second context keeps the
                    // rasterizer busy meanwhile); 1..8
};

// The command line's forms: "phong"/"gouraud", "640x480", "#c8ccd4" or "0.78,0.8,0.83".
// Throw std::runtime_error naming the text and what is wrong (a size: "where: 'text' ...").
Shading parseShading(const std::string& name);
glm::ivec2 parseSize(const std::string& text, const std::string& where = "size");
glm::vec3 parseColour(const std::string& text);

// Throws std::runtime_error naming the bad field (size zero or too big, bad sample count,
// background or a palette colour outside 0..1, a camera or light offset out of range).
void validate(const RenderOptions& options);
void validate(const CameraOffset& camera);
void validate(const Lighting& light);

// Frames are 8-bit RGB images (image/image.h).
using image::Image;

// One camera of a view: a viewport of the image (pixels, top-left origin) and the
// world-to-clip transform. The split view has two (front left, side right).
struct ViewCamera {
  int x = 0, y = 0, width = 0, height = 0;
  glm::mat4 view{1.f}, projection{1.f};
};
std::vector<ViewCamera> viewCameras(const RenderOptions& options);

// Pixel position (x right, y down, top-left origin) of a face-frame point seen by `camera`.
glm::vec2 projectToImage(const ViewCamera& camera, const glm::vec3& point_mm);

// Draws meshes into an offscreen multisampled framebuffer and reads the pixels back, on
// threads of its own (use one Renderer from one thread at a time). The same meshes and
// options give the same pixels on the same machine. Each GL context redraws only where
// the mesh changed since the last frame it drew (a held pose costs its read-out); the
// frames match those drawn afresh (tested within 2 levels on 0.1 % of the pixels).
class Renderer {
 public:
  explicit Renderer(const RenderOptions& options);  // throws on a bad option or no context
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const face::TriangleMesh& mesh);  // submit + collect

  // Pipelined use, to draw frames in parallel and overlap the caller's work on the next
  // mesh: submit() queues a copy of the mesh (at most capacity() in flight: collect()
  // first), collect() waits for and returns the oldest submitted frame. render() wants
  // none pending. A bad mesh throws from submit(), a drawing failure from collect().
  void submit(const face::TriangleMesh& mesh);
  Image collect();
  int pending() const;
  int capacity() const;

  const RenderOptions& options() const;
  const std::string& description() const;  // back end and GL renderer, e.g. "EGL surfaceless, llvmpipe ..."

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders one still (with an optional caption) to a PNG file.
void renderStill(const face::TriangleMesh& mesh, const RenderOptions& options,
                 const std::string& png_path, const std::string& caption = "");

// ---- Clips ----------------------------------------------------------------------------

// The mesh of source frame i (at time i / fps); i runs over the source frames.
using FrameSource = std::function<face::TriangleMesh(int frame)>;

enum class ClipFormat { Video, PngFrames };
// PngFrames when `path` ends in '/', else Video (the container follows the extension).
ClipFormat clipFormatFor(const std::string& path);

struct ClipOptions {
  RenderOptions render;
  double fps = 25;                 // source and output frame rate (24, 25, 30 or any > 0)
  int frame_count = 0;             // source frames (for a sound track: common::frameCount of
                                   // its duration)
  std::string audio;               // sound track to mux (any file ffmpeg reads); empty: none
  bool silent = false;             // leave the sound out (the frame count still follows it)
  std::string caption;             // burned-in text; empty: none
  double speed = 1;                // < 1 slow motion: every source frame held 1/speed as long
  bool slowed_sound = false;       // with speed != 1, keep the sound, stretched to match
                                   // (ffmpeg atempo, pitch kept); otherwise it is dropped
  bool copy_sound = false;         // the sound is copied as it is (another clip's AAC
                                   // track: a mouth clip's), not encoded; speed 1 only
  ClipFormat format = ClipFormat::Video;
  std::function<void(double)> progress;  // 0..1, called on the caller's thread
};

// Whether a clip made with these options carries sound: an audio file, not silent, and at
// speed 1 or with the sound slowed to match.
bool clipHasSound(const ClipOptions& options);

// Source frames and output frames of a clip (ceil(source / speed)). Throws on bad options
// (fps, speed, no frames, more output frames than common::kMaxFrames).
// ffmpeg's video encoder arguments for every clip Phonoscope writes: H.264 (yuv420p,
// CRF 18), two encoder threads and bit-exact muxing, so the same frames give the same bytes.
std::vector<std::string> h264Arguments();

struct ClipFrames {
  int source = 0, output = 0;
};
ClipFrames clipFrames(const ClipOptions& options);

// Renders every output frame and writes the clip to `path` (a video file, or a folder of
// 000000.png, 000001.png, ... that must exist). The sound is muxed in the same ffmpeg run.
// Throws "path: problem" (ffmpeg missing or failing, unreadable audio, source errors); the
// caller owns the path (write to a temporary name and rename: common::AtomicOutput).
void writeClip(const FrameSource& source, const ClipOptions& options, const std::string& path);

// The image of source frame i, already composed (the clip's size: ClipOptions::render).
using ImageSource = std::function<Image(int frame)>;

// writeClip for frames the caller composes (side-by-side comparisons, source video with
// renders): the same frame counts, sound, caption, speed and formats; nothing is drawn.
void writeImageClip(const ImageSource& source, const ClipOptions& options, const std::string& path);

}  // namespace phonoscope::render
