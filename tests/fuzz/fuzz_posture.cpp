// libFuzzer target: the posture relations loader and fit (solver/spine/data/posture.json). Documented
// answer to a bad file: std::runtime_error naming the file and the field.
#include <cmath>
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "seatpan/spine/posture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = seatpan::fuzz::write_input_file(data, size, "posture.json");
  seatpan::spine::PostureRelations r;
  try {
    r = seatpan::spine::load_posture_relations(path);
  } catch (const std::runtime_error&) {
    return 0;
  }
  // The fitted relations feed every posture: an accepted file must not give NaN or infinite fits.
  if (!std::isfinite(r.back_offset_ratio) || !std::isfinite(r.support_gain_deg_per_mm)) __builtin_trap();
  return 0;
}
