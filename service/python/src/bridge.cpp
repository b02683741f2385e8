// Everything the Python module needs from the job layer (JSON codec, run_job) and the DDS client.
#include "bridge.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/dds/answer_json.hpp"
#include "seatpan/dds/client.hpp"
#include "seatpan/dds/domain.hpp"

namespace seatpan::python {

namespace {

app::JobSpec parse_job(const std::string& job_json) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(job_json);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("job is not valid JSON: ") + e.what());
  }
  return app::spec_from_json(j);
}

std::string answer_text(const char* status, const std::string& message, nlohmann::json result = {}) {
  if (!result.is_object()) result = nlohmann::json::object();
  result["status"] = status;
  result["message"] = message;
  result["cached"] = false;
  return result.dump();
}

}  // namespace

std::string checked_job(const std::string& job_json) { return app::to_json(parse_job(job_json)).dump(); }

std::string run_local(const std::string& job_json, const ProgressSink& progress,
                      const std::atomic<bool>* cancel) {
  try {
    const app::JobSpec spec = parse_job(job_json);
    app::ProgressFn fn;
    if (progress)
      fn = [&](const app::Progress& p) {
        progress({"", p.evaluations, p.max_evaluations, p.best_angle_deg, p.best_objective, p.phase});
      };
    const app::JobResult r = app::run_job(spec, fn, cancel);
    // The message the service answers an OK with (service.cpp), so both paths read alike.
    return answer_text("OK", r.message.empty() ? "ok" : r.message, app::to_json(r));
  } catch (const app::JobCancelled& e) {
    return answer_text("CANCELLED", fmt::format("cancelled ({})", e.what()));
  } catch (const std::invalid_argument& e) {
    return answer_text("INVALID_REQUEST", e.what());
  } catch (const std::exception& e) {
    return answer_text("SOLVER_FAILURE", fmt::format("solver failure: {}", e.what()));
  }
}

struct ServiceLink::Impl {
  Impl(dds_domainid_t domain, std::string client_id, const std::optional<dds::Security>& security)
      : client(domain, std::move(client_id), security) {}
  dds::Client client;
};

ServiceLink::ServiceLink(std::optional<int> domain, std::string client_id,
                         std::optional<std::string> security, std::optional<std::string> identity)
    : domain_(static_cast<int>(dds::resolve_domain(domain))) {
  const auto profile = dds::resolve_security(security, identity, "client");
  if (profile && domain_ == static_cast<int>(DDS_DOMAIN_DEFAULT)) domain_ = 0;  // see dds/domain.hpp
  if (client_id.empty()) {
    // host:pid plus a counter: two links in one process must not share a client id, or their
    // generated request ids would collide (dds::Client numbers requests per client object).
    static std::atomic<unsigned> links{0};
    client_id = fmt::format("{}.py{}", dds::default_client_id(), ++links);
  }
  impl_ = std::make_unique<Impl>(static_cast<dds_domainid_t>(domain_), std::move(client_id), profile);
}

ServiceLink::~ServiceLink() = default;

const std::string& ServiceLink::client_id() const { return impl_->client.client_id(); }

bool ServiceLink::wait_for_service(std::chrono::duration<double> timeout) {
  return impl_->client.wait_for_service(timeout);
}

std::string ServiceLink::publish(const std::string& job_json) {
  return impl_->client.publish(parse_job(job_json));
}

std::optional<std::string> ServiceLink::await_any(const std::set<std::string>& ids,
                                                  std::chrono::duration<double> timeout,
                                                  const ProgressSink& progress) {
  std::function<void(const dds::ProgressUpdate&)> fn;
  if (progress)
    fn = [&](const dds::ProgressUpdate& p) {
      progress({p.request_id, static_cast<int>(p.evaluations), static_cast<int>(p.max_evaluations),
                p.best_angle_deg, p.best_objective, p.phase});
    };
  auto r = impl_->client.await_any(ids, timeout, fn);
  if (!r) return std::nullopt;
  nlohmann::json j = dds::to_json(r->answer);
  j["request_id"] = r->request_id;
  j["service_id"] = r->service_id;
  j["service_version"] = r->service_version;
  return j.dump();
}

}  // namespace seatpan::python
