// Rigging any head (issue 13): its landmarks found by rendering it front-on and running the
// 68-point landmark model on the render (trace::traceImage), each detected point carried
// back onto the head's surface along its camera ray, then the head rigged on them
// (face::rigCharacter).
//
// Before the render the head is framed as the default head is (a uniform scale and shift
// of its bounds onto the default head's: x centred, crown and front aligned), so the front
// view sees it whole; the landmarks are returned in the head's own frame.
#pragma once

#include "face/character.h"
#include "trace/trace.h"

#include <map>
#include <string>

namespace phonoscope::pipeline {

struct HeadLandmarks {
  std::map<std::string, face::Vec3> points;  // rig landmark names, the head's own frame
  std::map<std::string, double> image_px;    // detected point to its surface point's projection
};

// Throws "source: problem" when no face is found on the render.
HeadLandmarks findHeadLandmarks(const face::TriangleMesh& head, const trace::LandmarkModel& model,
                                const std::string& source);

// The render findHeadLandmarks runs the landmark model on (for --review-style checks and
// tests): the head framed as the default head, front view, 800 x 800.
image::Image frontRender(const face::TriangleMesh& head);

// Rigs the head of `mesh_path` (OBJ, PLY) from the landmarks of `landmarks_path` (JSON,
// face::readLandmarks) or, when that is empty, from its front render.
face::Character rigHeadFile(const std::string& mesh_path, const std::string& landmarks_path,
                            const std::string& landmark_model = trace::kDefaultLandmarkModel);

}  // namespace phonoscope::pipeline
