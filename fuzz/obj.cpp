// libFuzzer target: Wavefront OBJ text (si::ParseObj). Errors are expected; crashes, UB, leaks and hangs are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "world/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseObj(bytes, "fuzz.obj");
  return 0;
}
