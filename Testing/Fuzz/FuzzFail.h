// fail(): how a fuzz target reports a broken invariant (libFuzzer saves the input that did it).
#ifndef QL_FUZZ_FAIL_H
#define QL_FUZZ_FAIL_H

#include <cstdio>
#include <cstdlib>
#include <string>

namespace qlfuzz
{
/// Prints `what` and aborts: libFuzzer saves the input as a crash artifact.
[[noreturn]] inline void fail(const std::string& what)
{
  std::fprintf(stderr, "quadlayout fuzz: invariant broken: %s\n", what.c_str());
  std::abort();
}
} // namespace qlfuzz

#endif
