// Allowed: its own folder, models, the MuJoCo adapters, third parties.
#include "control/tof_pose.h"
#include "models/kinematics/camera_platform.h"
#include "mujoco_adapter/mujoco_handles.h"
#include <Eigen/Core>
#include <mujoco/mujoco.h>
