#ifndef QL_MEMORY_BUDGET_H
#define QL_MEMORY_BUDGET_H

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ql
{

/// Thrown when a stage would need more memory than its budget; the message says what for, how
/// much and what to do about it.
class MemoryBudgetExceeded : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A limit on the memory of the structures whose size the input does not bound: the candidates
/// of the port graph (they grow with the trace lengths, quadratically in the worst case) and the
/// conflict pairs (quadratic in the pieces per face). Their builders charge what they hold as
/// they grow and stop with MemoryBudgetExceeded past the limit, so that the user gets a message
/// instead of the system's out-of-memory killer. `bytes` 0: no limit.
struct MemoryBudget
{
  std::size_t bytes = 0;

  /// Throws MemoryBudgetExceeded when `used` bytes are over the limit; `what` names the
  /// structure and its size so far ("the port graph (1200 candidates, 56000 pieces so far)").
  void charge(std::size_t used, const std::string& what) const
  {
    if (bytes == 0 || used <= bytes)
      return;
    std::ostringstream message;
    message << what << " needs more than " << mebibytes(used) << " MiB, over the memory budget of "
            << mebibytes(bytes)
            << " MiB; raise the budget (quadlayout --max-memory) or reduce the port graph "
               "(a larger --epsilon)";
    throw MemoryBudgetExceeded(message.str());
  }

  static std::size_t mebibytes(std::size_t bytes) { return (bytes + (1u << 20) - 1) >> 20; }
};

} // namespace ql

#endif
