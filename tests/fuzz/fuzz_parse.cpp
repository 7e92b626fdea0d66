// libFuzzer: the instance parser on arbitrary bytes. It must either return an
// instance or throw Input_error; anything else (crash, other exception,
// sanitizer report, hang) is a bug.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ponyx::Instance in =
        ponyx::parse_instance(std::string_view(reinterpret_cast<const char*>(data), size));
    if (in.robots.empty()) __builtin_trap();  // the parser promises at least one robot
    for (const ponyx::Robot& r : in.robots)
      if (r.speed <= 0) __builtin_trap();  // ... and positive speeds
  } catch (const ponyx::Input_error&) {
  }
  return 0;
}
