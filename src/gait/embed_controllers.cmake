# Writes OUT (a .cpp) holding every file of the shipped controller sets under DATA as string literals,
# so the command line walks with them from any folder. Run by the gait layer's build (cmake -P).
file(GLOB files RELATIVE "${DATA}" "${DATA}/*/*.fll" "${DATA}/*/style.json")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  file(READ "${DATA}/${f}" text)
  string(APPEND body "    {\"${f}\", R\"fuzzygait_embed(${text})fuzzygait_embed\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from data/controllers by src/gait/embed_controllers.cmake; do not edit.
#include \"fuzzygait/gait/builtin_controllers.hpp\"

namespace fuzzygait::gait {

std::span<const BuiltinFile> builtin_controller_files() {
  static const BuiltinFile files[] = {
${body}  };
  return files;
}

}  // namespace fuzzygait::gait
")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
