#ifndef QL_CLI_JSON_WRITER_H
#define QL_CLI_JSON_WRITER_H

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace qlcli
{

/// A flat-or-nested JSON object built in insertion order (deterministic output).
class JsonObject
{
public:
  JsonObject& add(const std::string& key, long long value);
  JsonObject& add(const std::string& key, int value)
  {
    return add(key, static_cast<long long>(value));
  }
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value)
  {
    return add(key, std::string(value));
  }
  JsonObject& add(const std::string& key, const JsonObject& value);
  JsonObject& add(const std::string& key, const std::vector<std::string>& values);

  /// Adds every member of `other` after this object's members.
  JsonObject& append(const JsonObject& other);

  void write(std::ostream& out, int indent = 0) const;
  /// One "  key  value" line per member, for the plain-text output of the commands.
  void writeTable(std::ostream& out) const;

private:
  std::vector<std::pair<std::string, std::string>> members_; ///< key, serialised value
};

/// JSON string literal of `text` (quotes and escapes).
std::string jsonQuote(const std::string& text);

} // namespace qlcli

#endif
