// Spaces after the #.
#  include   "runner/run/run_context.h"
