# The project's own targets build warnings-clean, and warnings are errors, so they stay clean.
function(ocpgen_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic -Werror)
endfunction()
