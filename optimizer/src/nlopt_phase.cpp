#include "nlopt_phase.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "seatpan/optimizer/algorithm.hpp"

namespace seatpan::optimizer::detail {
namespace {

// NLopt 2.7.1 takes no std::function; the context travels through void*.
struct Context {
  EvaluationSession* session;
  const NloptPhase* phase;
  std::exception_ptr error;
  bool budget_hit = false;
  int calls = 0;
};

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free only*/,
                  void* data) {
  auto& c = *static_cast<Context*>(data);
  ++c.calls;
  // BOBYQA may step a rounding error outside the bounds (nlopt#625): evaluate the clamped point.
  std::vector<double> xc(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xc[i] = std::clamp(x[i], c.phase->lower[i], c.phase->upper[i]);
  try {
    return c.session->evaluate(xc).objective;
  } catch (const BudgetExhausted&) {
    c.budget_hit = true;
  } catch (...) {
    c.error = std::current_exception();
  }
  throw nlopt::forced_stop();
}

nlopt::algorithm algorithm_by_name(const std::string& name) {
  // nlopt_algorithm_name() gives a description, not the enum's spelling: map the names we offer.
  static const std::pair<const char*, nlopt::algorithm> table[] = {
      {"GN_DIRECT", nlopt::GN_DIRECT},
      {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
      {"GN_DIRECT_NOSCAL", nlopt::GN_DIRECT_NOSCAL},
      {"GN_DIRECT_L_NOSCAL", nlopt::GN_DIRECT_L_NOSCAL},
      {"GN_ORIG_DIRECT", nlopt::GN_ORIG_DIRECT},
      {"GN_ORIG_DIRECT_L", nlopt::GN_ORIG_DIRECT_L},
      {"LN_BOBYQA", nlopt::LN_BOBYQA},
      {"LN_COBYLA", nlopt::LN_COBYLA},
      {"LN_SBPLX", nlopt::LN_SBPLX},
      {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
  };
  for (const auto& [n, a] : table)
    if (name == n) return a;
  throw std::invalid_argument(
      fmt::format("unknown algorithm '{}'; valid: {}", name, valid_algorithm_names()));
}

}  // namespace

PhaseReport run_nlopt_phase(EvaluationSession& session, const NloptPhase& phase) {
  PhaseReport report{phase.phase, phase.algorithm, "", "", 0, 0};
  const int before = session.points();
  session.set_phase(phase.phase);
  session.set_phase_limit(before + phase.budget);

  nlopt::opt opt(algorithm_by_name(phase.algorithm), static_cast<unsigned>(phase.x0.size()));
  opt.set_lower_bounds(phase.lower);
  opt.set_upper_bounds(phase.upper);
  opt.set_xtol_abs(phase.xtol);
  // Our budget is enforced in the session (strict); NLopt's maxeval only guards against an algorithm
  // circling among cached points for ever.
  opt.set_maxeval(10 * phase.budget + 10);
  if (phase.initial_step) opt.set_initial_step(*phase.initial_step);
  Context ctx{&session, &phase, nullptr, false, 0};
  opt.set_min_objective(trampoline, &ctx);

  std::vector<double> x = phase.x0;
  double f = 0.0;
  try {
    report.nlopt_result = nlopt_result_name(opt.optimize(x, f));
    report.stop_reason = report.nlopt_result == "XTOL_REACHED"
                             ? fmt::format("step below xtol = {} deg", phase.xtol)
                             : fmt::format("NLopt returned {}", report.nlopt_result);
  } catch (const nlopt::roundoff_limited&) {
    // Documented as "typically a useful result"; the best evaluated point is kept anyway.
    report.nlopt_result = "ROUNDOFF_LIMITED";
    report.stop_reason = "NLopt stopped on round-off; best evaluated point kept";
  } catch (const std::exception& e) {
    session.set_phase_limit(-1);
    if (ctx.error) std::rethrow_exception(ctx.error);
    if (!ctx.budget_hit)
      throw std::runtime_error(
          fmt::format("NLopt {} failed in the {} phase: {}", phase.algorithm, phase.phase, e.what()));
    report.nlopt_result = "MAXEVAL_REACHED";
    report.stop_reason =
        session.points() >= session.capped_budget()
            ? fmt::format("evaluation budget (maxeval = {}) used up", session.capped_budget())
            : fmt::format("phase budget of {} evaluation(s) used", phase.budget);
  }
  session.set_phase_limit(-1);
  report.evaluations = session.points() - before;
  report.calls = ctx.calls;
  return report;
}

}  // namespace seatpan::optimizer::detail
