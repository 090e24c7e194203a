// Parsers of option values: each names the option in its error (a
// UsageError), so that every bad value reads the same way.
#ifndef scanline_render_ValueParsing_h
#define scanline_render_ValueParsing_h

#include "EnumNames.h"
#include "Options.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace scanline
{
std::string Trim(const std::string& s);

/// The fields of s between separators, each trimmed.
std::vector<std::string> Split(const std::string& s, char sep);

double ParseDouble(const std::string& option, const std::string& text);
double ParseDoubleIn(const std::string& option, const std::string& text, double lo, double hi);
double ParsePositive(const std::string& option, const std::string& text);
int ParseInt(const std::string& option, const std::string& text, long lo, long hi);
/// 1|true|on|yes or 0|false|off|no.
bool ParseBool(const std::string& option, const std::string& text);
Vec3 ParseVec3(const std::string& option, const std::string& text);

/// text, when it is one of choices.
std::string Choice(
  const std::string& option, const std::string& text, const std::vector<std::string>& choices);

/// The value named text in the table.
int ParseEnum(const std::string& option, const std::string& text, const EnumNames& names);

/// WxH (or WXH), each in tool::imageSize.
void ParseSize(const std::string& option, const std::string& text, int& w, int& h);

/// Exactly `count` comma-separated numbers; `form` names them in the error.
std::vector<double> ParseNumbers(
  const std::string& option, const std::string& text, std::size_t count, const char* form);

/// Transfer-function points "s:o,..." and "s:r:g:b,...": the values after
/// the scalar in [0,1].
std::vector<std::array<double, 2>> ParseOpacityPoints(
  const std::string& option, const std::string& text);
std::vector<std::array<double, 4>> ParseColorPoints(
  const std::string& option, const std::string& text);
}

#endif
