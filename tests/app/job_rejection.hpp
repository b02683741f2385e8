#pragma once
// What app::validate says of a job ("" when it accepts it): the app tests' one way to read a refusal.
#include <stdexcept>
#include <string>

#include "seatpan/app/schema.hpp"

namespace seatpan::app::testing {

inline std::string rejection(const JobSpec& s) {
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace seatpan::app::testing
