// The fitting library: traced mouth keys (keys.h: the keys file format and importers),
// tracing them from video of the actor (trace.h), and fitting muscle tensions to them.
#pragma once

#include "fitting/keys.h"
#include "fitting/trace.h"
