#include "seatpan/dds/replica_set.hpp"

namespace seatpan::dds {

namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t h, std::string_view text) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  // A separator byte that no id contains (ids are printable): ("ab","c") and ("a","bc") hash apart.
  h ^= 0xffu;
  h *= kFnvPrime;
  return h;
}

// FNV's low bits mix poorly for short, similar inputs; the splitmix64 finaliser spreads every input bit.
std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

}  // namespace

std::uint64_t rendezvous_weight(std::string_view service_id, std::string_view client_id,
                                std::string_view request_id) {
  return mix(fnv1a(fnv1a(fnv1a(kFnvOffset, service_id), client_id), request_id));
}

ReplicaSet::ReplicaSet(std::string self) : self_(std::move(self)) { members_.insert(self_); }

bool ReplicaSet::add(const std::string& service_id) { return members_.insert(service_id).second; }

bool ReplicaSet::remove(const std::string& service_id) {
  if (service_id == self_) return false;
  return members_.erase(service_id) > 0;
}

const std::string& ReplicaSet::winner(std::string_view client_id, std::string_view request_id) const {
  const std::string* best = &self_;
  std::uint64_t best_weight = rendezvous_weight(self_, client_id, request_id);
  for (const auto& m : members_) {
    const std::uint64_t w = rendezvous_weight(m, client_id, request_id);
    if (w > best_weight || (w == best_weight && m > *best)) {
      best = &m;
      best_weight = w;
    }
  }
  return *best;
}

}  // namespace seatpan::dds
