#include "seatpan/app/report.hpp"

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"

namespace seatpan::app {

ReportData run_report(const JobSpec& spec, double step_deg, int mode_shapes, const ProgressFn& progress,
                      const std::atomic<bool>* cancel) {
  validate(spec);
  const auto phase = [&](const char* name) {
    if (progress) progress(Progress{0, 0, 0.0, 0.0, name});
  };
  phase("stht");
  const auto options = evaluation_options(spec.excitation, cancel);
  try {
    ReportData d{build_model(spec, 0.0), {}, {}, step_deg, {}, {}};
    d.stht = spine::evaluate(d.model, options);
    d.angles = run_sweep(spec, step_deg, progress, cancel);
    if (mode_shapes > 0) {
      phase("modes");
      d.prestress = fe::static_analysis(d.model.model);
      fe::throw_if_cancelled(options.cancelled, "after the mode shapes' static preload");
      d.modes =
          fe::ModalAnalysis(d.model.model)
              .solve(fe::ModalOptions{.count = mode_shapes, .cancelled = options.cancelled}, &d.prestress);
    }
    return d;
  } catch (const fe::Cancelled& e) {
    throw JobCancelled(e.what());
  }
}

}  // namespace seatpan::app
