// The speech map (SPEC 6): from phoneme timings, fitted keys or the sound's opening to
// per-frame tension tracks for the face. Its parts: tension timelines and phase files
// (timeline.h), the tracks every sync makes (tracks.h) and their mouth measured through
// the face model (measure.h), phone timings (phonemes.h), visemes (visemes.h), phonetic
// keys (phonetic.h), fitted keys and the audio-only jaw (fitted.h), sealed lips (seal.h),
// the exposure sheet (exposure.h). Uses: common, face, nlohmann-json. Recognition (PocketSphinx) is in
// recognition/, the fit (Ceres) in fitting/.
#pragma once

#include "speechmap/exposure.h"
#include "speechmap/fitted.h"
#include "speechmap/measure.h"
#include "speechmap/phonemes.h"
#include "speechmap/phonetic.h"
#include "speechmap/seal.h"
#include "speechmap/timeline.h"
#include "speechmap/tracks.h"
#include "speechmap/visemes.h"
