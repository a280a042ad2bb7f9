// Temporary: the old path of pioneer_tracking/sim/metrics.hpp, for the includers outside the core
// and the simulator until they name the new one. Not installed; remove once nothing includes it.
#pragma once

#include "pioneer_tracking/sim/metrics.hpp"
