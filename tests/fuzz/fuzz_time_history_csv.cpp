// libFuzzer target: the acceleration time-history file reader (solver/comfort, excitation_files.hpp). Any
// input must be refused with std::runtime_error or give a history that its own check() accepts, at least
// 1 s long (the MTVV window) with >= 2 samples, as the format promises.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/comfort/excitation_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "time_history.csv");
  seatpan::comfort::TimeHistory th;
  try {
    th = seatpan::comfort::read_time_history_csv(path);
  } catch (const std::runtime_error&) {
    return 0;  // a refusal with a message is the expected answer to bad input
  }
  if (th.acceleration_ms2.size() < 2 || !(th.dt_s > 0.0)) __builtin_trap();
  try {
    th.check("fuzz");
  } catch (...) {
    __builtin_trap();  // the reader accepted what the rest of the code refuses
  }
  return 0;
}
