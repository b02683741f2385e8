// libFuzzer target: the quarter-car data file loader (solver/comfort/data/quarter_car.json). Any input must
// be refused with std::runtime_error or std::invalid_argument, or give a car that passes check().
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/comfort/quarter_car.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "quarter_car.json");
  seatpan::comfort::QuarterCar car;
  try {
    car = seatpan::comfort::load_quarter_car(path);
  } catch (const std::runtime_error&) {
    return 0;
  } catch (const std::invalid_argument&) {
    return 0;
  }
  try {
    car.check();
  } catch (...) {
    __builtin_trap();  // the loader accepted what the car's own check refuses
  }
  return 0;
}
