// Internal: a few objects for the whole process, lent to one user at a time. A pool and
// not a thread_local, so that callers who plan each query on a new thread (OMPL's
// benchmark does) reuse the objects, and their warm memory, too.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace homotopath::detail {

/// At most Kept objects wait between uses (as many as ran at once lately).
template <class T, std::size_t Kept>
class ObjectPool {
 public:
  /// A pooled object, or a new one.
  std::unique_ptr<T> take() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        std::unique_ptr<T> object = std::move(free_.back());
        free_.pop_back();
        return object;
      }
    }
    return std::make_unique<T>();
  }
  /// Back into the pool (the caller has readied it for its next user), or freed.
  void give_back(std::unique_ptr<T> object) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (free_.size() < Kept) free_.push_back(std::move(object));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<T>> free_;
};

}  // namespace homotopath::detail
