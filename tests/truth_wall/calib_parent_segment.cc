// Must not compile: a path relative to calib/ may not leave its view.
#include "../sim/laser_tracker.h"
