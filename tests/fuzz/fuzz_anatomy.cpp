// libFuzzer target: the anatomy data file loader (solver/spine/data/anatomy.json). Documented answer to a
// bad file: std::runtime_error naming the file and the field; anything else escaping is a finding.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/spine/anatomy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "anatomy.json");
  try {
    (void)seatpan::spine::load_anatomy(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
