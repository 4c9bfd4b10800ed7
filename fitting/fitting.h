// The fitting library: traced mouth keys (keys.h: the keys file format and importers),
// tracing them from video of the actor (trace.h), carrying them into model space
// (model_space.h) and fitting muscle tensions to them with Ceres (fit.h).
#pragma once

#include "fitting/fit.h"
#include "fitting/keys.h"
#include "fitting/model_space.h"
#include "fitting/trace.h"
