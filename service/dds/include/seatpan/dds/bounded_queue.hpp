#pragma once
// A bounded multi-producer multi-consumer queue: the service's admission control. try_push never blocks
// (a full queue is answered BUSY); pop blocks until an item arrives or the queue is closed.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace seatpan::dds {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {}

  bool try_push(T item) {
    {
      std::lock_guard lock(mutex_);
      if (closed_ || items_.size() >= capacity_) return false;
      items_.push_back(std::move(item));
    }
    ready_.notify_one();
    return true;
  }

  // For work admitted once already (resumed after a restart): queued even beyond the capacity.
  void push_beyond_capacity(T item) {
    {
      std::lock_guard lock(mutex_);
      items_.push_back(std::move(item));
    }
    ready_.notify_one();
  }

  // Empty optional once the queue is closed (items still queued are handed out by drain()).
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return closed_ || !items_.empty(); });
    if (closed_) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    return item;
  }

  // Closes the queue and returns what was still waiting in it.
  std::vector<T> close_and_drain() {
    std::vector<T> rest;
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
      for (auto& item : items_) rest.push_back(std::move(item));
      items_.clear();
    }
    ready_.notify_all();
    return rest;
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace seatpan::dds
