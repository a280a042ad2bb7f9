// Temporary: the old path of pioneer_tracking/sim/profile.hpp, for the includers outside the core
// and the simulator until they name the new one. Not installed; remove once nothing includes it.
#pragma once

#include "pioneer_tracking/sim/profile.hpp"
