# Warnings as errors on the project's own targets only; third-party headers come in as SYSTEM
# includes through their imported targets and are not affected.
function(ecosim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow
                                           -Wnon-virtual-dtor -Wold-style-cast)
endfunction()
