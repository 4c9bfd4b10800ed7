#include "pipeline/rig.h"

#include "render/render.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>

namespace phonoscope::pipeline {

namespace {

constexpr int kRenderSide = 800;  // pixels: the face about 450 wide, 0.35 mm a pixel

// The rig landmarks on the skin and the dlib points (of the 68) that are them.
struct SurfaceLandmark {
  const char* name;
  int dlib;
};
constexpr SurfaceLandmark kSurface[] = {
    {"mouth_corner_r", 48}, {"mouth_corner_l", 54}, {"upper_lip", 51}, {"lower_lip", 57},
    {"nose_tip", 30},       {"nose_base", 33},      {"nasion", 27},
};
// The eyes' centres: the mean of each eye's six points, seen at the depth of the default
// rig's eye centres below its nasion (8 mm behind it; the lids may be holes).
constexpr int kEyeR = 36, kEyeL = 42;

// The head framed as the default head: p' = scale p + shift.
struct Framing {
  double scale = 1;
  glm::vec3 shift{0.f};
  glm::vec3 operator()(const glm::vec3& p) const { return float(scale) * p + shift; }
  face::Vec3 back(const glm::vec3& q) const {
    const glm::vec3 p = (q - shift) / float(scale);
    return face::Vec3(p.x, p.y, p.z);
  }
};

Framing framingOf(const face::TriangleMesh& head) {
  // The default head's bounds without its hair and shoulders (appended in a row), which a
  // read head does not have.
  static const face::TriangleMesh standard = [] {
    const face::PosedFace posed = face::poseFace(face::defaultFace(), {});
    face::TriangleMesh head;
    for (unsigned v = 0; v < posed.mesh.positions.size(); ++v)
      if (v < posed.hair.first_vertex || v >= posed.shoulders.end_vertex) head.positions.push_back(posed.mesh.positions[v]);
    return head;
  }();
  glm::vec3 lo0, hi0, lo, hi;
  face::bounds(standard, lo0, hi0);
  face::bounds(head, lo, hi);
  const glm::vec3 size0 = hi0 - lo0, size = hi - lo;
  if (!(size.x > 0 && size.y > 0)) throw std::runtime_error("the head is flat");
  Framing f;
  f.scale = std::min(size0.x / size.x, size0.y / size.y);
  const glm::vec3 s(float(f.scale));
  f.shift = glm::vec3((lo0.x + hi0.x) / 2 - s.x * (lo.x + hi.x) / 2, hi0.y - s.y * hi.y, hi0.z - s.z * hi.z);
  return f;
}

render::RenderOptions frontOptions() {
  render::RenderOptions o;
  o.width = o.height = kRenderSide;
  o.view = render::View::Front;
  o.threads = 1;
  return o;
}

face::TriangleMesh framed(const face::TriangleMesh& head, const Framing& f) {
  face::TriangleMesh out = head;
  for (auto& p : out.positions) p = f(p);
  face::computeNormals(out);
  return out;
}

// The front-most surface point of `mesh` seen at pixel `at`.
std::optional<glm::vec3> surfaceAt(const face::TriangleMesh& mesh, const std::vector<glm::vec2>& pixels, const std::vector<float>& depth,
                                   const Eigen::Vector2d& at) {
  std::optional<glm::vec3> best;
  float nearest = -1e30f;
  const glm::vec2 q(at.x(), at.y());
  for (const auto& t : mesh.triangles) {
    const glm::vec2 a = pixels[t.x], b = pixels[t.y], c = pixels[t.z];
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-9f) continue;
    const float wb = ((q.x - a.x) * (c.y - a.y) - (c.x - a.x) * (q.y - a.y)) / area;
    const float wc = ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / area;
    const float wa = 1 - wb - wc;
    if (wa < 0 || wb < 0 || wc < 0) continue;
    const float z = wa * depth[t.x] + wb * depth[t.y] + wc * depth[t.z];
    if (z <= nearest) continue;
    nearest = z;
    best = wa * mesh.positions[t.x] + wb * mesh.positions[t.y] + wc * mesh.positions[t.z];
  }
  return best;
}

// The point seen at pixel `at` on the plane z = depth (face frame).
glm::vec3 pointAtDepth(const render::ViewCamera& camera, const Eigen::Vector2d& at, float depth) {
  const glm::vec4 viewport(camera.x, camera.y, camera.width, camera.height);
  const glm::vec3 window(at.x(), camera.y + camera.height - (at.y() - camera.y), 0.f);
  const glm::vec3 near = glm::unProject(window, camera.view, camera.projection, viewport);
  const glm::vec3 far = glm::unProject(glm::vec3(window.x, window.y, 1.f), camera.view, camera.projection, viewport);
  return near + (far - near) * ((depth - near.z) / (far.z - near.z));
}

// Lips that touch (face/detail/mouth_cut.h): in two rows of vertices lying on each other, the
// vertices at one position facing apart and those joined by an edge to both of such a pair
// (the corners, where the rows meet); else, sharing the line's vertices, those of its fold.
template <class InBox>
std::vector<glm::vec3> touchingLips(const face::TriangleMesh& mesh, const std::set<std::pair<unsigned, unsigned>>& edges,
                                    InBox inBox) {
  std::map<std::tuple<float, float, float>, std::vector<unsigned>> at;
  for (unsigned v = 0; v < mesh.positions.size(); ++v)
    if (inBox(v)) at[{mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z}].push_back(v);
  std::map<unsigned, unsigned> twin;
  for (const auto& [p, group] : at)
    if (group.size() == 2 && glm::dot(mesh.normals[group[0]], mesh.normals[group[1]]) < 0)
      twin[group[0]] = group[1], twin[group[1]] = group[0];
  std::set<unsigned> out;
  for (const auto& [a, b] : edges)
    if (auto it = twin.find(b); it != twin.end() && edges.count({a, it->second}) && !twin.count(a)) out.insert(a);
  for (const auto& [a, b] : twin) out.insert(a);
  if (out.empty()) {  // or lips sharing the line's vertices: its fold edges (face::ContactLineOptions::fold_cosine)
    std::map<std::pair<unsigned, unsigned>, glm::vec3> normal;  // of the triangle winding each edge
    for (const auto& t : mesh.triangles)
      for (int e = 0; e < 3; ++e)
        normal[{t[e], t[(e + 1) % 3]}] = glm::normalize(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                                                   mesh.positions[t.z] - mesh.positions[t.x]));
    for (const auto& [e, n] : normal)
      if (auto it = normal.find({e.second, e.first}); it != normal.end() && inBox(e.first) && inBox(e.second) &&
                                                      glm::dot(n, it->second) < face::ContactLineOptions{}.fold_cosine)
        out.insert(e.first);
  }
  std::vector<glm::vec3> points;
  for (unsigned v : out) points.push_back(mesh.positions[v]);
  return points;
}

// The mouth slit's edges (edges of one triangle) seen inside the box of the detected outer
// lip (dlib 48-59) widened by half: their vertices; else the vertices of lips touching in two
// rows (touchingLips); or none.
std::vector<glm::vec3> slitVertices(const face::TriangleMesh& mesh, const std::vector<glm::vec2>& pixels,
                                    const trace::TracedFrame& face) {
  Eigen::Vector2d lo = face.points[48], hi = lo;
  for (int i = 48; i < 60; ++i) lo = lo.cwiseMin(face.points[i]), hi = hi.cwiseMax(face.points[i]);
  const Eigen::Vector2d margin = (hi - lo) * 0.25;
  lo -= margin, hi += margin;
  std::set<std::pair<unsigned, unsigned>> edges;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) edges.insert({t[e], t[(e + 1) % 3]});
  auto inBox = [&](unsigned v) {
    const glm::vec2 p = pixels[v];
    return p.x > lo.x() && p.x < hi.x() && p.y > lo.y() && p.y < hi.y();
  };
  std::vector<glm::vec3> out;
  for (const auto& [a, b] : edges)
    if (!edges.count({b, a}) && inBox(a)) out.push_back(mesh.positions[a]);
  return out.empty() ? touchingLips(mesh, edges, inBox) : out;
}

// The landmark model's mouth on an untextured head sits a few millimetres off the lips;
// where the head has an open slit, its ends are the mouth corners, and the lips' midpoints
// move with the corners' midpoint and spread.
void snapMouthToSlit(const std::vector<glm::vec3>& slit, const Framing& framing, HeadLandmarks& found) {
  if (slit.size() < 6) return;
  glm::vec3 right = slit.front(), left = slit.front();
  for (const glm::vec3& p : slit) {
    if (p.x < right.x) right = p;
    if (p.x > left.x) left = p;
  }
  const face::Vec3 r = framing.back(right), l = framing.back(left);
  face::Vec3& oldR = found.points["mouth_corner_r"];
  face::Vec3& oldL = found.points["mouth_corner_l"];
  const face::Vec3 oldCentre = (oldR + oldL) / 2, centre = (r + l) / 2;
  const double spread = (l - r).x() / (oldL - oldR).x();
  for (const char* name : {"upper_lip", "lower_lip"}) {
    face::Vec3& p = found.points[name];
    p = face::Vec3(centre.x() + spread * (p.x() - oldCentre.x()), p.y() + centre.y() - oldCentre.y(), p.z());
  }
  oldR = r, oldL = l;
}

}  // namespace

image::Image frontRender(const face::TriangleMesh& head) {
  render::Renderer renderer(frontOptions());
  return renderer.render(framed(head, framingOf(head)));
}

HeadLandmarks findHeadLandmarks(const face::TriangleMesh& head, const trace::LandmarkModel& model,
                                const std::string& source) {
  const Framing framing = framingOf(head);
  const face::TriangleMesh mesh = framed(head, framing);
  render::Renderer renderer(frontOptions());
  const image::Image image = renderer.render(mesh);
  const trace::TracedFrame face = trace::traceImage(image, model);
  if (!face.found) throw std::runtime_error(source + ": no face found on the head's front render");
  const render::ViewCamera camera = render::viewCameras(renderer.options()).front();
  std::vector<glm::vec2> pixels;
  std::vector<float> depth;
  for (const glm::vec3& p : mesh.positions) {
    pixels.push_back(render::projectToImage(camera, p));
    depth.push_back((camera.view * glm::vec4(p, 1.f)).z);
  }
  HeadLandmarks out;
  auto surface = [&](int dlib) {
    const auto hit = surfaceAt(mesh, pixels, depth, face.points[dlib]);
    if (!hit) throw std::runtime_error(source + ": landmark " + std::to_string(dlib) + " found off the head's surface");
    return *hit;
  };
  for (const SurfaceLandmark& s : kSurface) {
    const glm::vec3 hit = surface(s.dlib);
    out.points[s.name] = framing.back(hit);
    const glm::vec2 seen = render::projectToImage(camera, hit);
    out.image_px[s.name] = std::hypot(seen.x - face.points[s.dlib].x(), seen.y - face.points[s.dlib].y());
  }
  snapMouthToSlit(slitVertices(mesh, pixels, face), framing, out);
  const face::Rig standard = face::defaultRig();
  const double eye_depth = standard.landmarks.at("nasion").z() - standard.landmarks.at("eye_l").z();
  const float eye_z = framing(glm::vec3(0.f, 0.f, float(out.points["nasion"].z()))).z - float(eye_depth);
  for (auto [name, first] : {std::pair<const char*, int>{"eye_r", kEyeR}, {"eye_l", kEyeL}}) {
    Eigen::Vector2d centre(0, 0);
    for (int k = 0; k < 6; ++k) centre += face.points[first + k] / 6.0;
    out.points[name] = framing.back(pointAtDepth(camera, centre, eye_z));
  }
  return out;
}

face::Character rigHeadFile(const std::string& mesh_path, const std::string& landmarks_path,
                            const std::string& landmark_model) {
  const face::TriangleMesh head = face::readHeadMesh(mesh_path);
  if (!landmarks_path.empty())
    return face::rigCharacter(head, face::readLandmarks(landmarks_path), mesh_path, landmarks_path);
  const trace::LandmarkModel model(landmark_model);
  const HeadLandmarks found = findHeadLandmarks(head, model, mesh_path);
  face::Character c = face::rigCharacter(head, found.points, mesh_path, "render");
  for (const auto& [name, px] : found.image_px) c.fit.landmarks[name].image_px = px;
  return c;
}

}  // namespace phonoscope::pipeline
