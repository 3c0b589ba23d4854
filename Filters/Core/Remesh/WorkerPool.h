#ifndef QL_WORKER_POOL_H
#define QL_WORKER_POOL_H

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ql
{

/// A few threads kept for the many short parallel sections of the smoothing (a colour of a
/// sweep, a product of the relaxation's solve): starting a thread per section cost more than
/// the section's work for small ones, so sections below ~4 k points ran on one thread. `run`
/// calls job(0 .. parts - 1), part 0 on the calling thread, and returns when all are done; which
/// thread runs a part does not matter to a job that writes only its own part's data. A part that
/// throws: the other parts still finish, then `run` throws the exception (part 0's first).
class WorkerPool
{
public:
  /// `threads` in all, the calling thread included (so threads - 1 are started).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }

  /// job(0), ..., job(parts - 1); parts <= threads().
  void run(int parts, const std::function<void(int)>& job);

private:
  void work(int index);
  void startWorkers();

  int threads_ = 1;
  /// Started by the first run of more than one part: most smoothings of small meshes (below
  /// ~4 k points) run every section on the calling thread, and starting and joining a thread
  /// per remesh was about half of qex_duck_miq28's (16 quads: 0.18 -> 0.08 ms).
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int parts_ = 0, pending_ = 0;
  std::exception_ptr workerFailure_; ///< the first exception a worker's part threw in this run
  long long generation_ = 0;
  bool stop_ = false;
};

} // namespace ql

#endif
