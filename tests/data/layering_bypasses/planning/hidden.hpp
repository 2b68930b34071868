// A .hpp file.
#include "sim/laser_tracker.h"
