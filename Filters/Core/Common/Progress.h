#ifndef QL_PROGRESS_H
#define QL_PROGRESS_H

// Progress and abort of the long core operations other than the matching (STYLE's hook; the
// matching has MatchingOptions::progress): the VTK filters pass a callback that calls
// UpdateProgress and answers !AbortExecute, so that a million-quad stage is never silent for
// long and stops when asked.

#include <functional>
#include <stdexcept>

namespace ql
{

/// Called with the fraction of the operation done, in [0, 1]; false stops the operation.
using ProgressCallback = std::function<bool(double)>;

/// Thrown by an operation whose ProgressCallback said stop (nothing of its result is kept).
class OperationAborted : public std::runtime_error
{
public:
  OperationAborted()
    : std::runtime_error("aborted through the progress callback")
  {
  }
};

/// Reports `fraction` done (nothing without a callback); throws OperationAborted when the
/// callback says stop.
inline void reportProgress(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
    throw OperationAborted();
}

/// Reports every `stride` items of a loop over `count` as the fraction [from, to] of the whole
/// operation; a work count rather than a clock, so that the reports are the same on every run.
class ProgressTicker
{
public:
  ProgressTicker(const ProgressCallback& progress,
    long long count,
    double from,
    double to,
    long long stride = 1 << 16)
    : progress_(progress)
    , count_(count > 0 ? count : 1)
    , from_(from)
    , to_(to)
    , stride_(stride)
  {
  }
  /// Call once per item `i` (0-based).
  void tick(long long i) const
  {
    if (progress_ && i % stride_ == 0)
      reportProgress(progress_, from_ + (to_ - from_) * static_cast<double>(i) / count_);
  }

private:
  const ProgressCallback& progress_;
  long long count_;
  double from_, to_;
  long long stride_;
};

} // namespace ql

#endif
