#ifndef QL_CLI_COMMAND_LINE_H
#define QL_CLI_COMMAND_LINE_H

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace qlcli
{

/// A usage error: wrong flags or values. main() prints it with the usage line, exit code 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A subcommand's arguments: positional ones and `--name value` / `--flag` options.
class Arguments
{
public:
  /// Parses argv[first..]; `flags` take no value, `valued` take one. Unknown options throw.
  Arguments(int argc,
    char** argv,
    int first,
    const std::vector<std::string>& flags,
    const std::vector<std::string>& valued);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return options_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback, double lowest, double highest) const;
  int integer(const std::string& name, int fallback, int lowest, int highest) const;

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;
};

} // namespace qlcli

#endif
