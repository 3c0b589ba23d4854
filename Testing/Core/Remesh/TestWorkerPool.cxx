// The smoothing's thread pool (WorkerPool.h): every part runs once per call, on any number of
// parts up to the pool's threads, and a call returns only when all its parts are done.
#include "Remesh/WorkerPool.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

TEST(WorkerPool, EveryPartRunsOncePerCallAndIsDoneOnReturn)
{
  ql::WorkerPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  std::vector<long long> count(3, 0), expected(3, 0);
  for (int call = 0; call < 3000; ++call)
  {
    const int parts = 1 + call % 3;
    pool.run(parts, [&](int part) { ++count[part]; });
    for (int part = 0; part < parts; ++part)
      ++expected[part];
    // Read right after the call: a part still running, or run twice, shows here.
    ASSERT_EQ(count, expected) << "call " << call;
  }
  // The pool's own counts (`expected` is the test's): part 0 ran in every call, part 1 in the
  // two of three with at least two parts, part 2 in every third.
  EXPECT_EQ(count, (std::vector<long long>{ 3000, 2000, 1000 }));
}

TEST(WorkerPool, OneThreadRunsOnTheCaller)
{
  ql::WorkerPool pool(1);
  EXPECT_EQ(pool.threads(), 1);
  int runs = 0;
  pool.run(1, [&](int part) { runs += part + 1; });
  pool.run(0, [&](int) { runs += 100; });
  EXPECT_EQ(runs, 1);
}

namespace
{
/// The process's threads (Linux: one entry per thread in /proc/self/task); -1 elsewhere.
int processThreads()
{
  std::error_code error;
  int count = 0;
  for (std::filesystem::directory_iterator it("/proc/self/task", error), end; !error && it != end;
       it.increment(error))
    ++count;
  return error ? -1 : count;
}
} // namespace

TEST(WorkerPool, ThreadsStartWithTheFirstCallOfSeveralParts)
{
  // Counts the whole process's threads: right in a process of its own (ctest runs each test so),
  // not under a tool that starts threads of its own at the first pthread_create (TSan).
  const int before = processThreads();
  if (before < 0)
    GTEST_SKIP() << "/proc/self/task not readable: the threads cannot be counted here";
  ql::WorkerPool pool(3);
  int runs = 0;
  for (int call = 0; call < 10; ++call)
    pool.run(1, [&](int) { ++runs; });
  EXPECT_EQ(processThreads(), before) << "a pool of single-part calls started threads";
  pool.run(3, [&](int) { ++runs; });
  EXPECT_EQ(processThreads(), before + 2);
  EXPECT_EQ(runs, 13);
}

TEST(WorkerPool, APartThatThrowsStillLetsTheOthersFinish)
{
  // Part 0 (the caller) or a worker's part throws: run waits for every other part (they use the
  // caller's frame), then throws; the pool keeps working for the next calls.
  ql::WorkerPool pool(3);
  for (const int throwing : { 0, 1, 2 })
  {
    std::vector<int> done(3, 0);
    EXPECT_THROW(pool.run(3,
                   [&](int part)
                   {
                     if (part == throwing)
                       throw std::runtime_error("part " + std::to_string(part));
                     std::this_thread::sleep_for(std::chrono::milliseconds(20));
                     done[part] = 1;
                   }),
      std::runtime_error)
      << "part " << throwing;
    for (int part = 0; part < 3; ++part)
      EXPECT_EQ(done[part], part == throwing ? 0 : 1) << "part " << part << " of " << throwing;
  }
  int runs = 0;
  std::mutex counting;
  pool.run(3,
    [&](int)
    {
      std::lock_guard<std::mutex> lock(counting);
      ++runs;
    });
  EXPECT_EQ(runs, 3);
}
