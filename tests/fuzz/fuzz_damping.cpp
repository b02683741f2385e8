// libFuzzer target: the modal damping file loader (solver/spine/data/damping.json). Documented answer to a
// bad file: std::runtime_error naming the file; an accepted ratio lies in (0, 1).
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/spine/damping.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "damping.json");
  try {
    const double z = seatpan::spine::load_damping_ratio(path);
    if (!(z > 0.0 && z < 1.0)) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
