# Writes OUTPUT, a C++ file holding every TEMPLATE_DIR/*.mustache as a string, so the ocpgen
# program needs no template folder at run time. Run as: cmake -DOUTPUT=... -DTEMPLATE_DIR=... -P
file(GLOB templates ${TEMPLATE_DIR}/*.mustache)
list(SORT templates)
set(entries "")
foreach(path ${templates})
  get_filename_component(file ${path} NAME)
  string(REGEX REPLACE "\\.mustache$" "" name ${file})
  file(READ ${path} text)
  string(APPEND entries "    {\"${name}\", R\"ocpgen_template(${text})ocpgen_template\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// Generated from templates/*.mustache by generator/emit/embed_templates.cmake.\n"
"#include <map>\n#include <string>\n\n#include \"emit/template_renderer.hpp\"\n\n"
"namespace ocpgen::emit {\n\n"
"const std::map<std::string, std::string>& embedded_templates() {\n"
"  static const std::map<std::string, std::string> templates = {\n${entries}  };\n"
"  return templates;\n}\n\n}  // namespace ocpgen::emit\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
