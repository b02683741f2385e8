#pragma once
// The two ways an optimisation or a sweep can end without a result. Both are distinct types so the
// service can answer "cancelled" or "model failed at θ = …" instead of a generic failure.
#include <stdexcept>
#include <string>
#include <vector>

namespace seatpan::optimizer {

// The caller's cancel flag became true. Thrown between evaluations, after NLopt has been force-stopped;
// an evaluator that polls the flag itself may throw it from inside an evaluation, which the session
// passes on as a cancellation (not an EvaluationError) naming the point.
struct Cancelled : std::runtime_error {
  Cancelled(const std::string& what, int evaluations_done)
      : std::runtime_error(what), evaluations(evaluations_done) {}
  int evaluations;  // FE evaluations completed before the stop
};

// An exception escaped the evaluator (or the objective rejected its metrics). The message names the
// evaluator, the design point and the original cause; `point` keeps the point for the caller.
struct EvaluationError : std::runtime_error {
  EvaluationError(const std::string& what, std::vector<double> at)
      : std::runtime_error(what), point(std::move(at)) {}
  std::vector<double> point;
};

// "x = {17.3} deg" style formatting used in every message that names a design point.
std::string format_point(const std::vector<double>& x);

}  // namespace seatpan::optimizer
