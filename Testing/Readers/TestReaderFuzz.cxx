// Fuzz-style robustness of the OFF and OBJ readers: every truncation of valid files, random
// mutations of them and random bytes either read or fail cleanly (an error naming the file, the
// executive told, an empty output), and never crash. Seeds are fixed and in the failure messages.
// Also: 2 GiB of garbage is rejected in bounded memory. (The libFuzzer targets, with coverage
// guidance and sanitizers, are in Testing/Fuzz.)
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshOBJReader.h"
#include "vtkQuadMeshOFFReader.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using ql::readertest::read;
using ql::readertest::ReadOutcome;
using ql::readertest::ScratchDirectory;

namespace
{
const std::string validOFF = "# a comment\nCOFF 7 4 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n"
                             "1.5 1e0 0 1 1 1 # c\n0 1 -0.25 0 0 0\n-1 1 0 0 0 0 0\n\n"
                             "-1 0 0 1 1 1\n0 -1 0 1 1 1\n"
                             "3 0 1 2\n4 0 2 3 1 255 0 0\n5 0 3 4 5 6\n6 6 5 4 3 2 1\n";
const std::string validOBJ =
  "# grid\nmtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 2 0 0\nvt 0 0\n"
  "vn 0 0 1\nv 0 1 0\nv 1 1 0\nv 2 1 0\ng top\nf 1/1/1 2/1/1 5/1/1 4/1/1\n"
  "f -5//1 -4//1 -1//1 -2//1\nv 0 2 0\nv 1 2 0 1.0\nv 2 2 0\n"
  "s off\nf 4/1 5 8 7\nf 5 6 \\\n 9 8\nl 1 2\n";

/// Reads `bytes` as `name` with `Reader`; fails the test unless it read or failed cleanly.
template<typename Reader>
void expectReadOrCleanError(const ScratchDirectory& dir,
  const std::string& name,
  const std::string& bytes)
{
  const std::string file = dir.write(name, bytes);
  const ReadOutcome outcome = read<Reader>(file);
  ASSERT_NE(outcome.output, nullptr);
  if (outcome.succeeded())
  {
    const vtkIdType points = outcome.output->GetNumberOfPoints();
    for (const auto& polygon : ql::readertest::polygonsOf(outcome.output))
    {
      ASSERT_GE(polygon.size(), 3u);
      for (vtkIdType id : polygon)
      {
        ASSERT_TRUE(id >= 0 && id < points) << "point id " << id << " of " << points;
      }
    }
    return;
  }
  EXPECT_TRUE(outcome.filterError && outcome.executiveError) << outcome.errors;
  EXPECT_NE(outcome.errors.find(file + ", line "), std::string::npos)
    << "no '<file>, line <n>' in: " << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 0);
  EXPECT_EQ(outcome.output->GetNumberOfCells(), 0);
}

/// `text` with `edits` random byte replacements, insertions and deletions.
std::string mutate(std::string text, std::mt19937& random, int edits)
{
  static const std::string alphabet = "0123456789 -+.eE/#\n\r\tvfOFFnanif\\\x01\xff";
  for (int i = 0; i < edits; ++i)
  {
    const std::size_t at = text.empty() ? 0 : random() % (text.size() + 1);
    const char c =
      random() % 4 == 0 ? static_cast<char>(random() % 256) : alphabet[random() % alphabet.size()];
    switch (random() % 3)
    {
      case 0:
        if (at < text.size())
        {
          text[at] = c;
        }
        break;
      case 1:
        text.insert(at, 1, c);
        break;
      default:
        if (at < text.size())
        {
          text.erase(at, 1);
        }
        break;
    }
  }
  return text;
}

std::string randomBytes(std::mt19937& random, std::size_t length)
{
  std::string bytes(length, '\0');
  for (char& c : bytes)
  {
    c = static_cast<char>(random() % 256);
  }
  return bytes;
}
} // namespace

TEST(ReaderFuzz, ValidFilesReadCompletely)
{
  ScratchDirectory dir;
  const ReadOutcome off = read<vtkQuadMeshOFFReader>(dir.write("valid.off", validOFF));
  ASSERT_TRUE(off.succeeded()) << off.errors;
  EXPECT_EQ(off.output->GetNumberOfPolys(), 4);
  const ReadOutcome obj = read<vtkQuadMeshOBJReader>(dir.write("valid.obj", validOBJ));
  ASSERT_TRUE(obj.succeeded()) << obj.errors;
  EXPECT_EQ(obj.output->GetNumberOfPoints(), 9);
  EXPECT_EQ(obj.output->GetNumberOfPolys(), 4);
}

TEST(ReaderFuzz, EveryTruncationOfOFF)
{
  ScratchDirectory dir;
  for (std::size_t length = 0; length <= validOFF.size(); ++length)
  {
    SCOPED_TRACE("prefix of " + std::to_string(length) + " bytes");
    expectReadOrCleanError<vtkQuadMeshOFFReader>(dir, "prefix.off", validOFF.substr(0, length));
  }
}

TEST(ReaderFuzz, EveryTruncationOfOBJ)
{
  ScratchDirectory dir;
  for (std::size_t length = 0; length <= validOBJ.size(); ++length)
  {
    SCOPED_TRACE("prefix of " + std::to_string(length) + " bytes");
    expectReadOrCleanError<vtkQuadMeshOBJReader>(dir, "prefix.obj", validOBJ.substr(0, length));
  }
}

TEST(ReaderFuzz, RandomMutationsAndGarbage)
{
  ScratchDirectory dir;
  for (unsigned seed = 1; seed <= 300; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    const int edits = 1 + static_cast<int>(random() % 8);
    expectReadOrCleanError<vtkQuadMeshOFFReader>(
      dir, "mutated.off", mutate(validOFF, random, edits));
    expectReadOrCleanError<vtkQuadMeshOBJReader>(
      dir, "mutated.obj", mutate(validOBJ, random, edits));
    const std::string garbage = randomBytes(random, random() % 600);
    expectReadOrCleanError<vtkQuadMeshOFFReader>(dir, "garbage.off", garbage);
    expectReadOrCleanError<vtkQuadMeshOBJReader>(dir, "garbage.obj", garbage);
    // Garbage after a plausible start, so that the parsers get past their headers.
    expectReadOrCleanError<vtkQuadMeshOFFReader>(dir, "tail.off", "OFF\n3 1 0\n" + garbage);
    expectReadOrCleanError<vtkQuadMeshOBJReader>(dir, "tail.obj", "v 0 0 0\nf " + garbage);
  }
}

TEST(ReaderFuzz, HugeCountsDoNotAllocateUpFront)
{
  ScratchDirectory dir;
  expectReadOrCleanError<vtkQuadMeshOFFReader>(
    dir, "huge.off", "OFF\n999999999999 999999999999 0\n0 0 0\n");
  expectReadOrCleanError<vtkQuadMeshOFFReader>(
    dir, "hugeface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999999 0 1 2\n");
  expectReadOrCleanError<vtkQuadMeshOFFReader>(
    dir, "overflow.off", "OFF\n99999999999999999999999 1 0\n");
  expectReadOrCleanError<vtkQuadMeshOBJReader>(
    dir, "overflow.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n");
  expectReadOrCleanError<vtkQuadMeshOBJReader>(
    dir, "min.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n");
}

// --- Bounded memory: a 2 GiB file of garbage is rejected at its first bad line, without being
// read whole. The peak resident size (VmHWM, reset through /proc/self/clear_refs) must grow by
// far less than the file; reading it whole would take at least its size.
namespace
{
constexpr std::uintmax_t twoGiB = std::uintmax_t(2) << 30;
constexpr long long boundKiB = 192 * 1024; // the reader's line limit is 16 MiB

/// VmHWM of this process in KiB, after resetting it to the current size; -1 when unsupported.
long long resetPeakResidentKiB()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  if (!clear)
  {
    return -1;
  }
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::stoll(line.substr(6));
    }
  }
  return -1;
}

long long peakResidentKiB()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::stoll(line.substr(6));
    }
  }
  return -1;
}

/// Reads `file` with `Reader`; expects a failure naming `line` and `what`, and a peak resident
/// size that grew by less than boundKiB.
template<typename Reader>
void expectRejectedInBoundedMemory(const std::string& file, int line, const std::string& what)
{
  const long long before = resetPeakResidentKiB();
  if (before < 0)
  {
    GTEST_SKIP() << "/proc/self/clear_refs cannot reset the peak resident size here";
  }
  const ReadOutcome outcome = read<Reader>(file);
  const long long growth = peakResidentKiB() - before;
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_NE(
    outcome.errors.find(file + ", line " + std::to_string(line) + ": " + what), std::string::npos)
    << outcome.errors;
  EXPECT_LT(growth, boundKiB) << "the peak resident size grew by " << growth << " KiB";
}

/// A 2 GiB sparse file (no disk used): `start`, then NUL bytes to the end.
std::string sparseFile(const ScratchDirectory& dir,
  const std::string& name,
  const std::string& start)
{
  const std::string file = dir.write(name, start);
  std::filesystem::resize_file(file, twoGiB);
  return file;
}
} // namespace

TEST(ReaderFuzz, TwoGiBOfNulBytesAreRejectedInBoundedMemory)
{
  ScratchDirectory dir;
  expectRejectedInBoundedMemory<vtkQuadMeshOBJReader>(
    sparseFile(dir, "zeros.obj", ""), 1, "a NUL byte: binary data");
  expectRejectedInBoundedMemory<vtkQuadMeshOFFReader>(
    sparseFile(dir, "zeros.off", ""), 1, "a NUL byte: binary data");
  // Plausible text first, garbage after it.
  expectRejectedInBoundedMemory<vtkQuadMeshOBJReader>(
    sparseFile(dir, "start.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"), 5, "a NUL byte");
  expectRejectedInBoundedMemory<vtkQuadMeshOFFReader>(
    sparseFile(dir, "start.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), 5, "a NUL byte");
}

TEST(ReaderFuzz, TwoGiBStreamOfTextWithoutNewlineIsRejectedInBoundedMemory)
{
  // 2 GiB of 'x' streamed through a FIFO (nothing on disk): the reader stops at its line limit,
  // so the writer gets only a little more than 16 MiB out before the reader hangs up.
  ScratchDirectory dir;
  const std::string fifo = dir.path("stream.obj");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::signal(SIGPIPE, SIG_IGN);
  std::atomic<std::uintmax_t> written{ 0 };
  std::thread writer(
    [&fifo, &written]()
    {
      int fd = -1;
      for (int attempt = 0; attempt < 1000 && fd < 0; ++attempt) // until the reader opens
      {
        fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd < 0)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      }
      if (fd < 0)
      {
        return;
      }
      fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
      const std::string block(1 << 16, 'x');
      while (written < twoGiB)
      {
        const ssize_t n = write(fd, block.data(), block.size());
        if (n <= 0)
        {
          break; // EPIPE: the reader closed the FIFO
        }
        written += static_cast<std::uintmax_t>(n);
      }
      close(fd);
    });
  expectRejectedInBoundedMemory<vtkQuadMeshOBJReader>(fifo, 1, "the line is longer than 16 MiB");
  writer.join();
  EXPECT_LT(written.load(), std::uintmax_t(64) << 20) << "the reader read far past its limit";
}
