// A client built against DesignRequest as schema 1 first shipped (seatpan_schema1.idl: the IDL of the
// first service, before seat_contact, calibration and the seat's members were appended), so that a test
// can check that such a client is still answered as before. It publishes one request for the lumped7
// model (the integration tests' cheap job: range 0-40 deg, weights 1,1, 0.1 g over 0.5-20 Hz, 100 points)
// and prints the answer as one JSON object:
//   schema1_client DOMAIN CLIENT_ID REQUEST_ID
// Exit 0 with an answer, 1 without one within 120 s. Links none of the project's DDS types (the current
// ones have the same C names).
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan_schema1.h"

namespace {

void copy(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }

bool matched(dds_entity_t writer, dds_entity_t reader) {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  dds_get_publication_matched_status(writer, &pub);
  dds_get_subscription_matched_status(reader, &sub);
  return pub.current_count > 0 && sub.current_count > 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: schema1_client DOMAIN CLIENT_ID REQUEST_ID\n");
    return 2;
  }
  const auto domain = static_cast<dds_domainid_t>(std::stoi(argv[1]));
  const std::string client_id = argv[2], request_id = argv[3];
  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) return 1;
  const dds_entity_t requests =
      dds_create_topic(participant, &seatpan_DesignRequest_desc, "seatpan_DesignRequest", nullptr, nullptr);
  const dds_entity_t results =
      dds_create_topic(participant, &seatpan_DesignResult_desc, "seatpan_DesignResult", nullptr, nullptr);
  dds_qos_t* wq = dds_create_qos();
  seatpan::dds::set_request_qos(wq);
  const dds_entity_t writer = dds_create_writer(participant, requests, wq, nullptr);
  dds_delete_qos(wq);
  dds_qos_t* rq = dds_create_qos();
  seatpan::dds::set_result_qos(rq);
  seatpan::dds::set_lossless_reader(rq);
  const dds_entity_t reader = dds_create_reader(participant, results, rq, nullptr);
  dds_delete_qos(rq);
  if (requests < 0 || results < 0 || writer < 0 || reader < 0) return 1;

  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!matched(writer, reader) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));

  seatpan_DesignRequest r{};
  copy(r.client_id, sizeof r.client_id, client_id);
  copy(r.request_id, sizeof r.request_id, request_id);
  r.seq = 1;
  r.schema_version = 1;
  r.angle_min_deg = 0.0, r.angle_max_deg = 40.0;
  r.weight_stht = 1.0, r.weight_pressure = 1.0;
  r.rms_g = 0.1, r.fmin_hz = 0.5, r.fmax_hz = 20.0, r.points = 100;
  copy(r.occupant, sizeof r.occupant, "m50");
  copy(r.mesh, sizeof r.mesh, "coarse");
  copy(r.model, sizeof r.model, "lumped7");
  copy(r.algorithm, sizeof r.algorithm, "default");
  r.xtol_deg = 0.1;
  r.maxeval = 25;
  if (dds_write(writer, &r) != DDS_RETCODE_OK) return 1;

  while (std::chrono::steady_clock::now() < end) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info{};
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    if (n > 0) {
      const auto* a = static_cast<const seatpan_DesignResult*>(samples[0]);
      const bool mine = info.valid_data && client_id == a->client_id && request_id == a->request_id;
      nlohmann::json j;
      if (mine)
        j = {{"status", static_cast<int>(a->status)},
             {"message", a->message},
             {"optimal_angle_deg", a->optimal_angle_deg},
             {"objective", a->objective},
             {"stht_peak", a->stht_peak},
             {"evaluations", a->evaluations._length},
             {"cached", a->cached}};
      dds_return_loan(reader, samples, n);
      if (mine) {
        std::printf("%s\n", j.dump().c_str());
        dds_delete(participant);
        return 0;
      }
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  dds_delete(participant);
  return 1;
}
