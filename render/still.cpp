// Stills: one frame rendered, captioned, written as PNG.
#include "render/render.h"

namespace phonoscope::render {

void renderStill(const face::TriangleMesh& mesh, const RenderOptions& options, const std::string& png_path,
                 const std::string& caption) {
  RenderOptions one = options;
  one.threads = 1;  // a single frame: one context is enough
  Image image = Renderer(one).render(mesh);
  image::Caption(caption, image.width, image.height).draw(image);
  image::writePng(image, png_path);
}

}  // namespace phonoscope::render
