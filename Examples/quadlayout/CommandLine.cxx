#include "CommandLine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace qlcli
{

//------------------------------------------------------------------------------
Arguments::Arguments(int argc,
  char** argv,
  int first,
  const std::vector<std::string>& flags,
  const std::vector<std::string>& valued)
{
  const auto listed = [](const std::vector<std::string>& names, const std::string& name)
  { return std::find(names.begin(), names.end(), name) != names.end(); };
  for (int i = first; i < argc; ++i)
  {
    std::string word = argv[i];
    if (word == "-o")
      word = "--output"; // the one short option, as in compilers
    if (word.size() < 3 || word.compare(0, 2, "--") != 0)
    {
      if (word.size() > 1 && word[0] == '-')
        throw UsageError("unknown option " + word);
      positional_.push_back(word);
      continue;
    }
    const std::string name = word.substr(2);
    if (listed(flags, name))
      options_[name] = "";
    else if (listed(valued, name))
    {
      if (i + 1 >= argc)
        throw UsageError("option " + word + " needs a value");
      options_[name] = argv[++i];
    }
    else
      throw UsageError("unknown option " + word);
  }
}

//------------------------------------------------------------------------------
std::string Arguments::text(const std::string& name, const std::string& fallback) const
{
  const auto it = options_.find(name);
  return it == options_.end() ? fallback : it->second;
}

//------------------------------------------------------------------------------
double Arguments::number(const std::string& name,
  double fallback,
  double lowest,
  double highest) const
{
  const auto it = options_.find(name);
  if (it == options_.end())
    return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(value) || value < lowest ||
    value > highest)
    throw UsageError("--" + name + " expects a number in [" + std::to_string(lowest) + ", " +
      std::to_string(highest) + "], got '" + it->second + "'");
  return value;
}

//------------------------------------------------------------------------------
int Arguments::integer(const std::string& name, int fallback, int lowest, int highest) const
{
  const double value = number(name, fallback, lowest, highest);
  if (value != std::floor(value))
    throw UsageError("--" + name + " expects an integer, got '" + text(name, "") + "'");
  return static_cast<int>(value);
}

} // namespace qlcli
