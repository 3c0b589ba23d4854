#include "Remesh/WorkerPool.h"

#include "Common/Assert.h"

#include <algorithm>
#include <exception>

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
    startWorkers();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    parts_ = parts;
    pending_ = parts - 1;
    ++generation_;
  }
  start_.notify_all();
  // The other parts use the caller's frame (the job's captures): wait for them even when a part
  // throws, then pass the exception on to the caller.
  std::exception_ptr failed;
  try
  {
    job(0);
  }
  catch (...)
  {
    failed = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
  if (!failed)
    std::swap(failed, workerFailure_);
  workerFailure_ = nullptr;
  if (failed)
    std::rethrow_exception(failed); // part 0's, else the first worker's
}

//------------------------------------------------------------------------------
void WorkerPool::startWorkers()
{
  // Before the first generation, so that each worker starts at seen 0. All or none: a pool
  // with fewer workers than threads_ would wait for parts nobody runs.
  try
  {
    for (int t = 1; t < threads_; ++t)
      workers_.emplace_back(&WorkerPool::work, this, t);
  }
  catch (...)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    start_.notify_all();
    for (std::thread& worker : workers_)
      worker.join();
    workers_.clear();
    stop_ = false;
    throw;
  }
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
    std::exception_ptr failed;
    try
    {
      (*job)(index);
    }
    catch (...)
    {
      failed = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (failed && !workerFailure_)
        workerFailure_ = failed;
      --pending_;
    }
    done_.notify_one();
  }
}

} // namespace ql
