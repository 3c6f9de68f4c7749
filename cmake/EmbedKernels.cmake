# Build-time step: inlines the #include "common/..." lines of the kernel sources (each header once)
# and writes them as one C++ string, so the binary needs no kernel files at run time.
# Usage: cmake -DKERNEL_DIR=... -DOUTPUT=... -DSOURCES=a.cl,b.cl -P EmbedKernels.cmake
function(inline_file path out_var)
  file(READ "${path}" text)
  string(REGEX MATCHALL "#include \"[^\"]+\"" includes "${text}")
  foreach(inc IN LISTS includes)
    string(REGEX REPLACE "#include \"([^\"]+)\"" "\\1" name "${inc}")
    # Like the C preprocessor: beside the including file first, then kernels/.
    get_filename_component(here "${path}" DIRECTORY)
    if(EXISTS "${here}/${name}")
      set(name "${here}/${name}")
    else()
      set(name "${KERNEL_DIR}/${name}")
    endif()
    get_filename_component(name "${name}" REALPATH)
    get_property(done GLOBAL PROPERTY HS_INLINED_${name})
    if(done)
      string(REPLACE "${inc}" "/* (already included) */" text "${text}")
    else()
      set_property(GLOBAL PROPERTY HS_INLINED_${name} TRUE)
      inline_file("${name}" body)
      string(REPLACE "${inc}" "${body}" text "${text}")
    endif()
  endforeach()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

string(REPLACE "," ";" SOURCES "${SOURCES}")
set(all "")
foreach(src IN LISTS SOURCES)
  inline_file("${KERNEL_DIR}/${src}" body)
  string(APPEND all "/* ---- ${src} ---- */\n${body}\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from kernels/ by cmake/EmbedKernels.cmake; do not edit.\n"
  "namespace hexsmooth {\nextern const char* const kKernelSource;\n"
  "const char* const kKernelSource = R\"HSCL(${all})HSCL\";\n}\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
