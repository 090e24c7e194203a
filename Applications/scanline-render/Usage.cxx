// --help, written from the option table: each group's heading, then one
// entry per option (its names and argument, then its help wrapped beside
// them), then the group's note.
#include "OptionTable.h"
#include "Options.h"

#include <sstream>

namespace scanline
{
namespace
{
const std::size_t kWidth = 80;      // wrap column
const std::size_t kHelpColumn = 35; // where an option's help starts
const std::string kIndent = "  ";

// Writes text from column `indent` on, wrapped at kWidth; the first line
// continues `line` (the option's label), or starts afresh when that is
// already too long.
void Wrap(std::ostream& os, std::string line, const std::string& text, std::size_t indent)
{
  std::istringstream words(text);
  std::string word;
  bool lineHasWords = false;
  auto pad = [&]()
  {
    if (line.size() + 1 > indent && !line.empty())
    {
      os << line << "\n";
      line.clear();
    }
    line.resize(indent, ' ');
  };
  pad();
  while (words >> word)
  {
    if (lineHasWords && line.size() + 1 + word.size() > kWidth)
    {
      os << line << "\n";
      line.assign(indent, ' ');
      lineHasWords = false;
    }
    line += (lineHasWords ? " " : "") + word;
    lineHasWords = true;
  }
  if (lineHasWords)
  {
    os << line << "\n";
  }
}

std::string Label(const OptionSpec& spec)
{
  std::string label = kIndent;
  for (std::size_t k = 0; k < spec.names.size(); ++k)
  {
    label += (k ? ", " : "") + spec.names[k];
  }
  if (!spec.argument.empty())
  {
    label += " " + spec.argument;
  }
  return label;
}
}

//------------------------------------------------------------------------------
void PrintUsage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options] [FILE]\n"
     << "Scan-line volume rendering of (intersecting) curvilinear and unstructured grids.\n"
     << "With no arguments at all, renders the demo scene '--demo overlap' to scanline.png.\n";
  for (const OptionGroup& group : OptionTable())
  {
    os << "\n";
    if (!group.heading.empty())
    {
      Wrap(os, "", group.heading, 0);
    }
    for (const OptionSpec& spec : group.options)
    {
      if (spec.help.empty())
      {
        os << Label(spec) << "\n";
      }
      else
      {
        Wrap(os, Label(spec), spec.help, kHelpColumn);
      }
    }
    if (!group.note.empty())
    {
      Wrap(os, "", group.note, 0);
    }
  }
  os << "\nExit status: 0 success, 1 rendering failed, 2 bad usage or unreadable input.\n";
}
}
