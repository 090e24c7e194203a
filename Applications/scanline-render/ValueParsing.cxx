#include "ValueParsing.h"

#include "ToolSettings.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace scanline
{
namespace
{
// "s:o,s:o,..." or "s:r:g:b,..." with the values after the scalar in [0,1].
template<std::size_t N>
std::vector<std::array<double, N>> ParsePointList(
  const std::string& option, const std::string& text, const char* form)
{
  std::vector<std::array<double, N>> points;
  for (const auto& item : Split(text, ','))
  {
    const auto fields = Split(item, ':');
    if (fields.size() != N)
    {
      throw UsageError(option + ": expected " + form + ", got '" + item + "'");
    }
    std::array<double, N> p;
    p[0] = ParseDouble(option, fields[0]);
    for (std::size_t c = 1; c < N; ++c)
    {
      p[c] = ParseDoubleIn(option, fields[c], 0.0, 1.0);
    }
    points.push_back(p);
  }
  return points;
}
}

std::string Trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos)
  {
    return std::string();
  }
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep)
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true)
  {
    const auto pos = s.find(sep, start);
    parts.push_back(
      Trim(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
    if (pos == std::string::npos)
    {
      break;
    }
    start = pos + 1;
  }
  return parts;
}

double ParseDouble(const std::string& option, const std::string& text)
{
  const std::string t = Trim(text);
  if (t.empty())
  {
    throw UsageError(option + ": expected a number, got an empty value");
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
  {
    throw UsageError(option + ": '" + text + "' is not a number");
  }
  if (errno == ERANGE || !std::isfinite(v))
  {
    throw UsageError(option + ": '" + text + "' is out of range");
  }
  return v;
}

double ParseDoubleIn(const std::string& option, const std::string& text, double lo, double hi)
{
  const double v = ParseDouble(option, text);
  if (v < lo || v > hi)
  {
    std::ostringstream os;
    os << option << ": " << text << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(os.str());
  }
  return v;
}

double ParsePositive(const std::string& option, const std::string& text)
{
  const double v = ParseDouble(option, text);
  if (!(v > 0))
  {
    throw UsageError(option + ": expected a positive number, got '" + text + "'");
  }
  return v;
}

int ParseInt(const std::string& option, const std::string& text, long lo, long hi)
{
  const std::string t = Trim(text);
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end == t.c_str() || *end != '\0')
  {
    throw UsageError(option + ": '" + text + "' is not an integer");
  }
  if (errno == ERANGE || v < lo || v > hi)
  {
    std::ostringstream os;
    os << option << ": " << text << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(os.str());
  }
  return static_cast<int>(v);
}

bool ParseBool(const std::string& option, const std::string& text)
{
  const std::string t = Trim(text);
  if (t == "1" || t == "true" || t == "on" || t == "yes")
  {
    return true;
  }
  if (t == "0" || t == "false" || t == "off" || t == "no")
  {
    return false;
  }
  throw UsageError(option + ": expected 0 or 1, got '" + text + "'");
}

Vec3 ParseVec3(const std::string& option, const std::string& text)
{
  const auto parts = Split(text, ',');
  if (parts.size() != 3)
  {
    throw UsageError(option + ": expected x,y,z, got '" + text + "'");
  }
  return { ParseDouble(option, parts[0]), ParseDouble(option, parts[1]),
    ParseDouble(option, parts[2]) };
}

std::string Choice(
  const std::string& option, const std::string& text, const std::vector<std::string>& choices)
{
  for (const auto& c : choices)
  {
    if (text == c)
    {
      return c;
    }
  }
  std::string all;
  for (const auto& c : choices)
  {
    all += (all.empty() ? "" : "|") + c;
  }
  throw UsageError(option + ": expected " + all + ", got '" + text + "'");
}

void ParseSize(const std::string& option, const std::string& text, int& w, int& h)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    throw UsageError(option + ": expected WxH (e.g. 500x500), got '" + text + "'");
  }
  w = ParseInt(option, text.substr(0, x), tool::imageSize.lo, tool::imageSize.hi);
  h = ParseInt(option, text.substr(x + 1), tool::imageSize.lo, tool::imageSize.hi);
}

int ParseEnum(const std::string& option, const std::string& text, const EnumNames& names)
{
  for (const EnumName& n : names)
  {
    if (text == n.name)
    {
      return n.value;
    }
  }
  throw UsageError(option + ": expected " + Alternatives(names) + ", got '" + text + "'");
}

std::vector<double> ParseNumbers(
  const std::string& option, const std::string& text, std::size_t count, const char* form)
{
  const auto parts = Split(text, ',');
  if (parts.size() != count)
  {
    throw UsageError(option + ": expected " + form + ", got '" + text + "'");
  }
  std::vector<double> values;
  for (const auto& p : parts)
  {
    values.push_back(ParseDouble(option, p));
  }
  return values;
}

std::vector<std::array<double, 2>> ParseOpacityPoints(
  const std::string& option, const std::string& text)
{
  return ParsePointList<2>(option, text, "s:o");
}

std::vector<std::array<double, 4>> ParseColorPoints(
  const std::string& option, const std::string& text)
{
  return ParsePointList<4>(option, text, "s:r:g:b");
}
}
