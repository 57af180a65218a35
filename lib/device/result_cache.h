// A bounded cache of results a device has simulated (tone value charts): least recently used
// entries go first, so a long-running process that renders many scenes holds at most
// `capacity` results. Thread-safe. Values are immutable and shared with their users.
#pragma once
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

namespace plb {

class ResultCache {
 public:
  explicit ResultCache(size_t capacity) : capacity_(capacity) {}
  // Returns the value stored under key (and marks it used), or nullptr.
  template <class T>
  std::shared_ptr<const T> find(const std::string& key) {
    std::lock_guard<std::mutex> g(mutex_);
    auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second);
    return std::static_pointer_cast<const T>(it->second->second);
  }
  // Stores a value, dropping the least recently used entries beyond the capacity.
  template <class T>
  void insert(const std::string& key, std::shared_ptr<const T> value) {
    std::lock_guard<std::mutex> g(mutex_);
    auto it = index_.find(key);
    if (it != index_.end()) order_.erase(it->second), index_.erase(it);
    order_.emplace_front(key, std::static_pointer_cast<const void>(std::move(value)));
    index_[key] = order_.begin();
    while (order_.size() > capacity_) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }
  size_t size() const {
    std::lock_guard<std::mutex> g(mutex_);
    return order_.size();
  }
  size_t capacity() const { return capacity_; }

 private:
  using Entry = std::pair<std::string, std::shared_ptr<const void>>;
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> order_;
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
};

}  // namespace plb
