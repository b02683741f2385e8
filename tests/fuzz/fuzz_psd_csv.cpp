// libFuzzer target: the PSD excitation file reader (solver/comfort, excitation_files.hpp). Any input must
// be refused with std::runtime_error or give a PSD that its own check() accepts, with the rows the file
// format promises (>= 2, increasing frequencies).
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/comfort/excitation_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "psd.csv");
  seatpan::comfort::Psd psd;
  try {
    psd = seatpan::comfort::read_psd_csv(path);
  } catch (const std::runtime_error&) {
    return 0;  // a refusal with a message is the expected answer to bad input
  }
  if (psd.frequency_hz.size() < 2 || psd.frequency_hz.size() != psd.density.size()) __builtin_trap();
  for (std::size_t i = 1; i < psd.frequency_hz.size(); ++i)
    if (!(psd.frequency_hz[i] > psd.frequency_hz[i - 1])) __builtin_trap();
  try {
    psd.check("fuzz");
  } catch (...) {
    __builtin_trap();  // the reader accepted what the rest of the code refuses
  }
  return 0;
}
