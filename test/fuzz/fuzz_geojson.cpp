// libFuzzer harness: the GeoJSON reader, with validation and the lon/lat
// projection (everything read_polygon_domain() does after reading the file).
// Refusals (CGAL_QD::Error) are the expected outcome; anything else (another
// exception, a sanitizer report, a timeout) is a bug.
#include <CGAL_QD/polygon_domain.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    CGAL_QD::parse_geojson(text);
  } catch (const CGAL_QD::Error&) {
  }
  return 0;
}
