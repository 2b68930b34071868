# Warnings (and -Werror when TESTBED_WERROR is on) for the testbed's own targets
# only; third-party headers are included as SYSTEM so they do not trip them.
function(testbed_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wold-style-cast)
  if(TESTBED_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
