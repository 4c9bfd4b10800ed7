// The character reader (--character FILE): any bytes are read as a character that poses, or
// refused. The mesh a character names is looked for beside it; the default face at rest is
// written there once as head.obj, which the seed characters (rigged from that same head by
// scripts/fuzz.sh) name.
#include "face/character.h"
#include "face/face_model.h"
#include "fuzz/fuzz.h"

#include <cmath>

namespace {

// The head the seed characters name, written before the first input (libFuzzer's
// initialisation is not timed: building the default face under the sanitizers takes seconds).
void writeHead() {
  using namespace phonoscope;
  face::writeMesh(face::poseMesh(face::defaultFace(), face::Pose{}), fuzz::folder() + "/head.obj");
}

void readCharacterFile(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const face::Character character = face::readCharacter(fuzz::fileWith(data, size, "character.json"));
  for (const glm::vec3& p : face::poseCharacter(character, {{"jaw", 0.5}}).positions)
    fuzz::require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  writeHead();
  return 0;
}

PHONOSCOPE_FUZZ_TARGET(readCharacterFile)
