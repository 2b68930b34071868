// Must not compile: spaces after the # change nothing.
#  include   "../runner/run/run_context.h"
