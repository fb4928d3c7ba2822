// libFuzzer harness: the mesh reader (OFF, OBJ, PLY, STL) on arbitrary bytes.
// The first byte picks the format, so one corpus covers the four parsers.
// Refusals (CGAL_QD::Error) are the expected outcome; anything else (another
// exception, a sanitizer report, a timeout) is a bug.
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_io.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  static const char* formats[] = {"off", "obj", "ply", "stl"};
  const std::string ext = formats[data[0] % 4];
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  CGAL_QD::Surface_mesh mesh;
  try {
    CGAL_QD::read_triangle_mesh_from_bytes(bytes, ext, "fuzz." + ext, mesh);
  } catch (const CGAL_QD::Error&) {
  }
  return 0;
}
