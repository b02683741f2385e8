#include "seatpan/dds/writer_id_limit.hpp"

#include <cstring>

#include "seatpan/dds/entity.hpp"

namespace seatpan::dds {

namespace {

template <std::size_t N>
std::string bounded(const char (&s)[N]) {
  return std::string(s, strnlen(s, N - 1));
}

bool filter(const void* sample, const dds_sample_info_t* info, void* arg) {
  return static_cast<WriterIdLimit*>(arg)->admit(*static_cast<const seatpan_DesignRequest*>(sample),
                                                 info->publication_handle);
}

}  // namespace

void WriterIdLimit::install(dds_entity_t topic) {
  dds_topic_filter f{};
  f.mode = DDS_TOPIC_FILTER_SAMPLE_SAMPLEINFO_ARG;
  f.f.sample_sampleinfo_arg = filter;
  f.arg = this;
  check(dds_set_topic_filter_extended(topic, &f), "dds_set_topic_filter_extended(DesignRequest)");
}

bool WriterIdLimit::admit(const seatpan_DesignRequest& r, dds_instance_handle_t writer) {
  std::string id = bounded(r.client_id);
  std::lock_guard lock(mutex_);
  auto& ids = ids_[writer];
  if (ids.contains(id)) return true;
  if (ids.size() < per_writer_ && pairs_ < total_) {
    ids.insert(std::move(id));
    ++pairs_;
    return true;
  }
  if (ids.empty()) ids_.erase(writer);
  if (refused_.size() < kMaxRefused)
    refused_.push_back({std::move(id), bounded(r.request_id), r.seq});
  else
    ++dropped_;
  return false;
}

std::vector<WriterIdLimit::Refused> WriterIdLimit::take_refused() {
  std::lock_guard lock(mutex_);
  return std::exchange(refused_, {});
}

void WriterIdLimit::retain(const std::set<dds_instance_handle_t>& matched_writers) {
  std::lock_guard lock(mutex_);
  for (auto it = ids_.begin(); it != ids_.end();) {
    if (matched_writers.contains(it->first)) {
      ++it;
    } else {
      pairs_ -= it->second.size();
      it = ids_.erase(it);
    }
  }
}

std::size_t WriterIdLimit::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace seatpan::dds
