#pragma once
// Which replica of a pool computes a request: rendezvous (highest-random-weight) hashing of the request's
// key (client id, request id) over the replicas alive now. Every replica evaluates the same function over
// the same members, so all agree on one winner with no coordinator; when a member leaves, only the
// requests it won move (to the next-highest weight), and a member that joins takes about 1/N of them.
// Pure logic, no DDS: the service feeds the membership from ServiceStatus (docs/service.md, "Replicas").
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

namespace seatpan::dds {

// The weight of `service_id` for the request (client_id, request_id): a 64-bit hash, the same in every
// process and on every host (FNV-1a with a splitmix64 finaliser; std::hash promises neither).
std::uint64_t rendezvous_weight(std::string_view service_id, std::string_view client_id,
                                std::string_view request_id);

class ReplicaSet {
 public:
  explicit ReplicaSet(std::string self);
  const std::string& self() const { return self_; }
  bool add(const std::string& service_id);     // true if it was not a member
  bool remove(const std::string& service_id);  // true if it was; self is always a member
  bool contains(const std::string& service_id) const { return members_.contains(service_id); }
  const std::set<std::string>& members() const { return members_; }
  // The member with the highest weight for the request (ties, practically impossible: the larger id).
  const std::string& winner(std::string_view client_id, std::string_view request_id) const;
  bool wins(std::string_view client_id, std::string_view request_id) const {
    return winner(client_id, request_id) == self_;
  }

 private:
  std::string self_;
  std::set<std::string> members_;
};

}  // namespace seatpan::dds
