// libFuzzer target: the validation of a DesignRequest sample from a peer (service/dds request_spec.cpp).
// The fuzz bytes fill every field of the wire struct: strings of any length (up to a full array with no
// terminating NUL, which a local writer can hand over), doubles of any bit pattern (NaN, infinities,
// subnormals) or near the valid ranges, and integers of any value. The validator must refuse with
// InvalidRequest or give a job that reads back identically through fill_request (what the client sends).
#include <array>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "seatpan/app/job_json.hpp"
#include "seatpan/dds/request_spec.hpp"

namespace {

// Reads the fuzz bytes front to back; past the end every read gives zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  template <class T>
  T raw() {
    std::array<std::uint8_t, sizeof(T)> b{};
    for (auto& x : b) x = byte();
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }

  // A string field: a length byte then that many bytes, truncated to the array; a length at or above the
  // array's size fills the array completely, leaving no NUL. A name from `names` when the length byte is
  // 0xff, so that the validation past the name checks is reached quickly.
  template <std::size_t N>
  void text(char (&dst)[N], std::initializer_list<std::string_view> names) {
    std::memset(dst, 0, N);
    const std::uint8_t len = byte();
    if (len == 0xff && names.size() > 0) {
      const auto name = names.begin()[byte() % names.size()];
      std::memcpy(dst, name.data(), std::min(name.size(), N - 1));
      return;
    }
    const std::size_t n = std::min<std::size_t>(len, N);
    for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<char>(byte());
  }

  // A double: any bit pattern, or `typical` scaled by a small factor, chosen by a selector byte.
  double number(double typical) {
    const std::uint8_t sel = byte();
    if (sel < 128) return raw<double>();
    return typical * (1.0 + (static_cast<double>(static_cast<std::int8_t>(byte())) / 64.0));
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  seatpan_DesignRequest r{};
  in.text(r.client_id, {"host:1234"});
  in.text(r.request_id, {"req-1"});
  r.seq = in.raw<std::uint64_t>();
  r.schema_version = in.byte() < 200 ? seatpan::dds::kSchemaVersion : in.raw<std::uint32_t>();
  r.angle_min_deg = in.number(5.0);
  r.angle_max_deg = in.number(30.0);
  r.weight_stht = in.number(0.5);
  r.weight_pressure = in.number(0.5);
  r.rms_g = in.number(0.1);
  r.fmin_hz = in.number(0.5);
  r.fmax_hz = in.number(20.0);
  r.points = in.byte() < 128 ? in.raw<std::uint32_t>() : in.byte() * 8u;
  in.text(r.occupant, {"f05", "m50", "m95"});
  r.body_mass_kg = in.byte() < 128 ? 0.0 : in.number(75.0);
  r.stature_m = in.byte() < 128 ? 0.0 : in.number(1.75);
  in.text(r.mesh, {"coarse", "default", "fine"});
  in.text(r.model, {"fe", "lumped7", "kim4"});
  in.text(r.algorithm, {"default", "LN_COBYLA", "GN_DIRECT_L", "LD_MMA"});
  r.xtol_deg = in.number(0.1);
  r.maxeval = in.byte() < 128 ? in.raw<std::uint32_t>() : in.byte();
  in.text(r.seat_contact, {"rigid", "tissue", "cushion", ""});
  in.text(r.calibration, {"none", "seated", ""});
  // The seat's optional numbers: a has_ flag (any byte: the wire's boolean may hold any value a local
  // writer puts there) and the value.
  r.has_back_angle_deg = in.byte() & 1;
  r.back_angle_deg = in.byte() < 128 ? 0.0 : in.number(20.0);
  r.lumbar_support_mm = in.byte() < 128 ? 0.0 : in.number(10.0);
  r.has_cushion_stiffness_n_per_mm3 = in.byte() & 1;
  r.cushion_stiffness_n_per_mm3 = in.byte() < 128 ? 0.0 : in.number(1e-4);
  r.has_cushion_damping_n_s_per_mm3 = in.byte() & 1;
  r.cushion_damping_n_s_per_mm3 = in.byte() < 128 ? 0.0 : in.number(1e-6);
  r.has_spine_share = in.byte() & 1;
  r.spine_share = in.byte() < 128 ? 0.0 : in.number(0.33);

  seatpan::dds::RequestPolicy policy;
  if (in.byte() & 1) policy.allowed_meshes = {"coarse"};
  seatpan::app::JobSpec spec;
  try {
    spec = seatpan::dds::spec_from_request(r, policy);
  } catch (const seatpan::dds::InvalidRequest&) {
    return 0;  // refused with a reason naming the field: the expected answer
  }
  // Accepted: what the client would send for this job must be accepted again as the same job.
  try {
    seatpan_DesignRequest again{};
    seatpan::dds::fill_request(again, spec, "host:1234", "req-1", r.seq);
    const auto back = seatpan::dds::spec_from_request(again, policy);
    if (seatpan::dds::content_key(back) != seatpan::dds::content_key(spec)) __builtin_trap();
    // Every field, not only those of the key: the job's JSON form (the schema's rows) is the same.
    if (seatpan::app::to_json(back) != seatpan::app::to_json(spec)) __builtin_trap();
  } catch (...) {
    __builtin_trap();
  }
  return 0;
}
