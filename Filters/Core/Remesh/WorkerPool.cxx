#include "Remesh/WorkerPool.h"

#include "Common/Assert.h"

#include <algorithm>

namespace ql
{

//------------------------------------------------------------------------------
WorkerPool::WorkerPool(int threads)
  : threads_(std::max(1, threads))
{
}

//------------------------------------------------------------------------------
WorkerPool::~WorkerPool()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_)
    worker.join();
}

//------------------------------------------------------------------------------
void WorkerPool::run(int parts, const std::function<void(int)>& job)
{
  QL_ASSERT(parts <= threads(), "more parts than threads");
  if (parts <= 1)
  {
    if (parts == 1)
      job(0);
    return;
  }
  if (workers_.empty())
    for (int t = 1; t < threads_; ++t) // before the first generation: each starts at seen 0
      workers_.emplace_back(&WorkerPool::work, this, t);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    parts_ = parts;
    pending_ = parts - 1;
    ++generation_;
  }
  start_.notify_all();
  job(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

//------------------------------------------------------------------------------
void WorkerPool::work(int index)
{
  long long seen = 0;
  for (;;)
  {
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_)
        return;
      seen = generation_;
      if (index >= parts_)
        continue;
      job = job_;
    }
    (*job)(index);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

} // namespace ql
