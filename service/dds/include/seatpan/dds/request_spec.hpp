#pragma once
// DesignRequest (the wire type) <-> app::JobSpec (what the job runs), with the validation of every field
// of a request that arrives from a peer. The DDS type bounds strings and sequences; this adds NaN/Inf,
// ranges, unknown names, unterminated strings, the schema version and the meshes this service allows.
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "seatpan.h"
#include "seatpan/app/job.hpp"

namespace seatpan::dds {

inline constexpr std::uint32_t kSchemaVersion = 1;
// The STHT points a request may ask for. The solver adds up to 15 points around each resonance in the
// band and 64 around the peak (spine::frequency_grid, refine_peak); the curve it returns must fit the
// seatpan_MAX_POINTS (2000) of a DesignResult, which leaves room for 62 resonances in the band.
inline constexpr std::uint32_t kMaxRequestPoints = 1000;

struct InvalidRequest : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct RequestPolicy {
  std::set<std::string> allowed_meshes{"coarse", "default", "fine"};
};

// The request's (client_id, request_id) when both are well-formed; throws InvalidRequest otherwise.
// Checked first so that even a bad request can be answered to the right client.
void check_ids(const seatpan_DesignRequest& r);

// Validates every field and returns the job; throws InvalidRequest("invalid field 'NAME': why").
app::JobSpec spec_from_request(const seatpan_DesignRequest& r, const RequestPolicy& policy);

// Fills a wire request from a job (used by the client). Throws InvalidRequest if a string exceeds its
// bound, so that the client fails with a clear message instead of dds_write failing.
void fill_request(seatpan_DesignRequest& out, const app::JobSpec& spec, std::string_view client_id,
                  std::string_view request_id, std::uint64_t seq);

// A canonical text of everything that determines a job's result: identical contents under a new
// request id may reuse the stored result (content dedup).
std::string content_key(const app::JobSpec& spec);

// Copies `text` into a bounded char array; throws InvalidRequest naming `field` if it does not fit.
void copy_bounded(char* dst, std::size_t capacity, std::string_view text, std::string_view field);
template <std::size_t N>
void copy_bounded(char (&dst)[N], std::string_view text, std::string_view field) {
  copy_bounded(dst, N, text, field);
}

}  // namespace seatpan::dds
