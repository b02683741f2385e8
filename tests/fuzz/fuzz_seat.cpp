// libFuzzer target: the seat data file loader (solver/spine/data/seat.json). Documented answer to a bad
// file: std::runtime_error naming the file and the field; an accepted file has a non-empty backrest.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/spine/seat.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "seat.json");
  try {
    const auto seat = seatpan::spine::load_seat_data(path);
    if (seat.backrest.levels.empty()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
