#pragma once
// The modal damping data file (solver/spine/data/damping.json): default_damping_ratio() in evaluation.hpp
// reads the installed one; this reads any file (the fuzz target and tests of malformed files).
#include <string>

namespace seatpan::spine {

// The modal damping ratio of `path`; throws std::runtime_error naming the file for an unreadable file,
// malformed JSON, a missing or non-numeric field, or a ratio outside (0, 1).
double load_damping_ratio(const std::string& path);

}  // namespace seatpan::spine
