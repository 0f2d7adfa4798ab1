# Writes OUT: a C++ table { file name, source } for every GLSL file in FILES.
set(body "#include <map>\n#include <string>\nnamespace cardio {\nconst std::map<std::string, std::string>& embeddedShaders() {\n  static const std::map<std::string, std::string> table = {\n")
foreach(f ${FILES})
  get_filename_component(name ${f} NAME)
  file(READ ${f} text)
  string(APPEND body "    {\"${name}\", R\"glsl(${text})glsl\"},\n")
endforeach()
string(APPEND body "  };\n  return table;\n}\n}  // namespace cardio\n")
file(WRITE ${OUT} "${body}")
