# Warnings and sanitizers, applied per target with partscope_target_defaults().
add_library(partscope_flags INTERFACE)
target_compile_options(partscope_flags INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false positives inside libstdc++ string code at -O2 (GCC bug 105329).
  target_compile_options(partscope_flags INTERFACE -Wno-restrict -Wno-free-nonheap-object)
endif()
if(PARTSCOPE_WERROR)
  target_compile_options(partscope_flags INTERFACE -Werror)
endif()
if(PARTSCOPE_SANITIZE)
  target_compile_options(partscope_flags INTERFACE -fsanitize=${PARTSCOPE_SANITIZE} -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=all)
  target_link_options(partscope_flags INTERFACE -fsanitize=${PARTSCOPE_SANITIZE})
endif()

function(partscope_target_defaults target)
  target_link_libraries(${target} PRIVATE partscope_flags)
endfunction()
