#include "JsonWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace qlcli
{

//------------------------------------------------------------------------------
std::string jsonQuote(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        }
        else
          out += c;
    }
  }
  return out + "\"";
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, long long value)
{
  members_.emplace_back(key, std::to_string(value));
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, double value)
{
  std::ostringstream out;
  out.precision(9);
  if (std::isfinite(value))
    out << value;
  else
    out << "null";
  members_.emplace_back(key, out.str());
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, bool value)
{
  members_.emplace_back(key, value ? "true" : "false");
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, const std::string& value)
{
  members_.emplace_back(key, jsonQuote(value));
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value)
{
  std::ostringstream out;
  value.write(out, 1);
  members_.emplace_back(key, out.str());
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::add(const std::string& key, const std::vector<std::string>& values)
{
  std::string list = "[";
  for (size_t i = 0; i < values.size(); ++i)
    list += (i ? ", " : "") + jsonQuote(values[i]);
  members_.emplace_back(key, list + "]");
  return *this;
}

//------------------------------------------------------------------------------
JsonObject& JsonObject::append(const JsonObject& other)
{
  members_.insert(members_.end(), other.members_.begin(), other.members_.end());
  return *this;
}

//------------------------------------------------------------------------------
void JsonObject::writeTable(std::ostream& out) const
{
  for (const auto& [key, value] : members_)
  {
    std::string label = key;
    std::replace(label.begin(), label.end(), '_', ' ');
    out << "  " << label << std::string(label.size() < 28 ? 28 - label.size() : 1, ' ') << value
        << "\n";
  }
}

//------------------------------------------------------------------------------
void JsonObject::write(std::ostream& out, int indent) const
{
  const std::string pad(2 * (indent + 1), ' ');
  out << "{\n";
  for (size_t i = 0; i < members_.size(); ++i)
    out << pad << jsonQuote(members_[i].first) << ": " << members_[i].second
        << (i + 1 < members_.size() ? ",\n" : "\n");
  out << std::string(2 * indent, ' ') << "}";
}

} // namespace qlcli
