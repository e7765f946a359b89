#include "parallel_cases.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace gsp::studies {

void forEachInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& body) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t k; (k = next++) < count;) {
      try {
        body(k);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(jobs > 1 ? static_cast<std::size_t>(jobs - 1) : 0);
  for (int t = 1; t < jobs; ++t)
    threads.emplace_back(work);
  work();
  for (std::thread& t : threads)
    t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gsp::studies
