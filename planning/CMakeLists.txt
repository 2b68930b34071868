# Planning: IK, FCL collision world, OMPL planners, shortcutting, Bézier
# smoothing, time parameterization. Populated by the planning issue; the target
# exists now so the runner links one layout.
add_library(testbed_planning INTERFACE)
target_link_libraries(testbed_planning INTERFACE testbed_models testbed::ompl fcl)
