#include "core/base/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace marionette {
namespace {

thread_local bool in_chunk = false;  // this thread is running a chunk: nested calls run inline

// One ParallelFor call: the chunks are taken in order from a shared counter.
struct Job {
  const std::function<void(int, int)>* fn = nullptr;
  int count = 0, grain = 1;
  std::atomic<int> next{0};
  std::atomic<int> chunks_left{0};
  int active = 0;  // workers inside Work(), guarded by the pool's mutex

  // Runs chunks until none is left.
  void Work() {
    in_chunk = true;
    for (int begin = next.fetch_add(grain); begin < count; begin = next.fetch_add(grain)) {
      (*fn)(begin, std::min(count, begin + grain));
      chunks_left.fetch_sub(1);
    }
    in_chunk = false;
  }
};

class Pool {
 public:
  explicit Pool(int threads) {
    for (int i = 1; i < threads; ++i) {
      workers_.emplace_back([this](std::stop_token stop) { Serve(stop); });
    }
  }
  ~Pool() {
    {
      std::lock_guard lock(mutex_);  // no worker is between its wait's test and its sleep
      for (std::jthread& w : workers_) w.request_stop();
    }
    wake_.notify_all();
  }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  void Run(Job* job) {
    {
      std::lock_guard lock(mutex_);
      job_ = job;
      ++generation_;
    }
    wake_.notify_all();
    job->Work();
    // Every chunk has run and every worker has left the job (it lives on this stack).
    std::unique_lock lock(mutex_);
    done_.wait(lock, [job] { return job->chunks_left.load() == 0 && job->active == 0; });
    job_ = nullptr;
  }

 private:
  void Serve(std::stop_token stop) {
    long seen = 0;
    while (true) {
      Job* job = nullptr;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop.stop_requested() || generation_ != seen; });
        if (stop.stop_requested()) return;
        seen = generation_;
        job = job_;
        if (job == nullptr) continue;
        ++job->active;
      }
      job->Work();
      std::lock_guard lock(mutex_);
      --job->active;
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable done_;
  Job* job_ = nullptr;
  long generation_ = 0;
  std::vector<std::jthread> workers_;  // last: stopped and joined first
};

int DefaultThreads() {
  if (const char* text = std::getenv("MARIONETTE_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && n >= 1 && n <= 256) return static_cast<int>(n);
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::mutex pool_mutex;             // guards `pool` (one ParallelFor at a time from outside chunks)
std::atomic<int> thread_count{0};  // the pool's threads, readable without the mutex
std::unique_ptr<Pool>& ThePool() {
  static std::unique_ptr<Pool> pool = [] {
    auto made = std::make_unique<Pool>(DefaultThreads());
    thread_count = made->threads();
    return made;
  }();
  return pool;
}

}  // namespace

void ParallelFor(int count, int grain, const std::function<void(int, int)>& fn) {
  grain = std::max(1, grain);
  if (count <= 0) return;
  if (in_chunk || count <= grain) {
    fn(0, count);
    return;
  }
  std::lock_guard lock(pool_mutex);
  Pool& pool = *ThePool();
  if (pool.threads() == 1) {
    fn(0, count);
    return;
  }
  Job job;
  job.fn = &fn;
  job.count = count;
  job.grain = grain;
  job.chunks_left = (count + grain - 1) / grain;
  pool.Run(&job);
}

int ThreadCount() {
  if (thread_count.load() == 0) {
    std::lock_guard lock(pool_mutex);
    ThePool();
  }
  return thread_count.load();
}

void SetThreadCount(int threads) {
  std::lock_guard lock(pool_mutex);
  std::unique_ptr<Pool>& pool = ThePool();
  if (pool->threads() != std::max(1, threads)) pool = std::make_unique<Pool>(std::max(1, threads));
  thread_count = pool->threads();
}

}  // namespace marionette
