#pragma once
// The per-peer bound on request instances. Cyclone's request reader keeps an instance per client id for as
// long as the writer that used it stays registered, within kReaderInstances; one live peer writing under
// thousands of client ids would fill it, and every later request (from anyone) would be rejected by Cyclone
// before the service saw it, in silence. This filter runs first (a topic filter, called on Cyclone's
// receive threads before a sample may create an instance): a writer may use at most `per_writer` client
// ids, and all writers together at most `total`, so the reader never reaches its limit. A refused request
// is remembered (bounded) for the service to answer BUSY.
#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "seatpan.h"

namespace seatpan::dds {

class WriterIdLimit {
 public:
  struct Refused {
    std::string client_id, request_id;
    std::uint64_t seq = 0;
  };

  WriterIdLimit(std::size_t per_writer, std::size_t total) : per_writer_(per_writer), total_(total) {}
  WriterIdLimit(const WriterIdLimit&) = delete;
  WriterIdLimit& operator=(const WriterIdLimit&) = delete;

  // Sets this as the filter of `topic`; call before the reader on `topic` is created.
  void install(dds_entity_t topic);
  // True if the request may enter the reader (its writer already uses its client id, or may add it).
  bool admit(const seatpan_DesignRequest& r, dds_instance_handle_t writer);
  // The requests refused since the last call (at most kMaxRefused; beyond, counted in dropped()).
  std::vector<Refused> take_refused();
  // Forgets the client ids of writers that are no longer matched (their instances are gone).
  void retain(const std::set<dds_instance_handle_t>& matched_writers);
  std::size_t per_writer() const { return per_writer_; }
  std::size_t dropped() const;

  static constexpr std::size_t kMaxRefused = 4096;

 private:
  const std::size_t per_writer_, total_;
  mutable std::mutex mutex_;
  std::map<dds_instance_handle_t, std::set<std::string>> ids_;
  std::size_t pairs_ = 0;  // sum of ids_[w].size()
  std::vector<Refused> refused_;
  std::size_t dropped_ = 0;
};

}  // namespace seatpan::dds
