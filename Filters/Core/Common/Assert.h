#ifndef QL_ASSERT_H
#define QL_ASSERT_H

#include <sstream>
#include <stdexcept>
#include <string>

namespace ql
{
namespace detail
{
[[noreturn]] inline void assertionFailed(const char* condition,
  const std::string& message,
  const char* file,
  int line)
{
  std::ostringstream out;
  out << file << ":" << line << ": invariant '" << condition << "' broken: " << message;
  throw std::logic_error(out.str());
}
} // namespace detail
} // namespace ql

/// Checks an internal invariant; a broken one is a bug, reported as std::logic_error with file
/// and line (geometry-central's GC_SAFETY_ASSERT). Never used for bad user input.
#define QL_ASSERT(condition, message)                                                              \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::ostringstream qlAssertMessage_;                                                         \
      qlAssertMessage_ << message;                                                                 \
      ::ql::detail::assertionFailed(#condition, qlAssertMessage_.str(), __FILE__, __LINE__);       \
    }                                                                                              \
  } while (false)

#endif
