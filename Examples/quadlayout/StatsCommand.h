#ifndef QL_CLI_STATS_COMMAND_H
#define QL_CLI_STATS_COMMAND_H

#include <string>

namespace qlcli
{

class Arguments;

/// The optional MESH argument of a subcommand; empty means the bundled default input.
std::string meshArgument(const Arguments& arguments);

/// `quadlayout stats [MESH] [--json]`: validation and base complex figures. Returns the exit
/// code (0 success, 1 invalid input, 2 usage error is thrown as UsageError).
int runStats(int argc, char** argv, int first);

/// `quadlayout bench [MESH] [--repeat N] [--until base-complex|graph] [--epsilon E] [--json]`:
/// times every stage up to `until` (default graph) N times; minimum, median, maximum per stage.
int runBench(int argc, char** argv, int first);

/// `quadlayout graph [MESH] [--epsilon E] [--json]`: the port graph's figures (paper Table 1:
/// |S|, |E_G|, |C_disj|, |C_diag|) with the time per stage.
int runGraph(int argc, char** argv, int first);

} // namespace qlcli

#endif
