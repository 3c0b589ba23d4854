#ifndef QL_CLI_STATS_COMMAND_H
#define QL_CLI_STATS_COMMAND_H

namespace qlcli
{

/// `quadlayout stats [MESH] [--json]`: validation and base complex figures. Returns the exit
/// code (0 success, 1 invalid input, 2 usage error is thrown as UsageError).
int runStats(int argc, char** argv, int first);

/// `quadlayout bench [MESH] [--repeat N] [--json]`: times every stage of `stats` N times and
/// reports the minimum and median per stage.
int runBench(int argc, char** argv, int first);

} // namespace qlcli

#endif
