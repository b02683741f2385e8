#pragma once
// Cancelling a running analysis from outside (a service stopping, Ctrl-C): the caller hands the analysis a
// check, the analysis polls it between its steps and inside its long loops (Lanczos steps) and throws
// Cancelled when it returns true. The check is a plain function, so that the analyses know nothing of
// signals, threads or DDS; it is called often and must be cheap (an atomic load).
#include <functional>
#include <stdexcept>
#include <string>

namespace seatpan::fe {

// Empty: never cancelled.
using CancelCheck = std::function<bool()>;

// An analysis stopped because its CancelCheck returned true. Not a failure of the model: callers map it
// to "cancelled", never to a solver error, and fallbacks that retry on std::runtime_error let it through.
struct Cancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws Cancelled("cancelled inside an evaluation, <where>") when `check` says so.
inline void throw_if_cancelled(const CancelCheck& check, const std::string& where) {
  if (check && check()) throw Cancelled("cancelled inside an evaluation, " + where);
}

}  // namespace seatpan::fe
