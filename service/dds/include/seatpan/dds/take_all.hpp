#pragma once
// take_all<N>(reader, on_sample): takes every sample a reader holds, N loaned at a time, and hands each
// (sample, info) to on_sample before the loan is returned. The service and the client read this way.
#include <dds/dds.h>

#include <array>

namespace seatpan::dds {

template <int N, typename F>
void take_all(dds_entity_t reader, F&& on_sample) {
  std::array<void*, N> samples{};
  std::array<dds_sample_info_t, N> infos{};
  for (;;) {
    samples.fill(nullptr);
    const dds_return_t n = dds_take(reader, samples.data(), infos.data(), N, N);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) on_sample(samples[i], infos[i]);
    dds_return_loan(reader, samples.data(), n);
    if (n < N) return;
  }
}

}  // namespace seatpan::dds
