// libFuzzer target: the calibrations file loader (solver/spine/data/calibrations.json), for the shipped
// calibration name and an unknown one. Documented answers: std::invalid_argument for an unknown name,
// std::runtime_error for a missing or malformed file or a value outside its range.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/spine/calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "calibrations.json");
  for (const char* name : {"seated", "fuzz"}) {
    try {
      (void)seatpan::spine::load_calibration(name, path);
    } catch (const std::runtime_error&) {
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
