// Must compile: what control/ may see (its own folder, models/, the MuJoCo
// adapter, and third-party headers), so the probes fail for the wall alone.
#include "control/median_filter.h"
#include "models/kinematics/kinematic_chain.h"
#include "mujoco_adapter/mujoco_handles.h"
#include <mujoco/mujoco.h>
