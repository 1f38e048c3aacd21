# Writes OUTPUT, a C++ source holding every file of TEMPLATE_DIR (report_templates/) as a string,
# so that the sphwall command carries its report templates and needs no install path.
# Run as: cmake -DTEMPLATE_DIR=... -DOUTPUT=... -P embed_templates.cmake
file(GLOB templates RELATIVE "${TEMPLATE_DIR}" "${TEMPLATE_DIR}/*.mustache" "${TEMPLATE_DIR}/*.css")
list(SORT templates)
set(entries "")
foreach(name IN LISTS templates)
  file(READ "${TEMPLATE_DIR}/${name}" text)
  string(FIND "${text}" ")sphwall_template" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${name} contains the raw-string delimiter )sphwall_template")
  endif()
  string(APPEND entries "      {\"${name}\", R\"sphwall_template(${text})sphwall_template\"},\n")
endforeach()
set(source "// Generated from report_templates/ by cmake/embed_templates.cmake; do not edit.
#include \"report/templates.hpp\"

namespace sphwall::report {

const std::map<std::string, std::string>& embedded_templates() {
  static const std::map<std::string, std::string> files{
${entries}  };
  return files;
}

}  // namespace sphwall::report
")
# Rewritten only when it changes, so an unchanged template does not trigger a rebuild.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
  if(old STREQUAL source)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${source}")
