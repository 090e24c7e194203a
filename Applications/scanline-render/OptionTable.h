// scanline-render's options, once: each entry's names, argument form, help
// text and the action that parses its value into Options. ParseOptions
// reads the table to parse argv, PrintUsage to write --help.
#ifndef scanline_render_OptionTable_h
#define scanline_render_OptionTable_h

#include "Options.h"

#include <functional>
#include <string>
#include <vector>

namespace scanline
{
/// What parsing collects: the options, and what was given for the checks
/// that need the whole command line (Options.cxx).
struct ParseState
{
  Options opt;
  bool outputGiven = false;
  bool demoGiven = false;
  bool demoScaleGiven = false;
  std::vector<std::string> plot3dSettings; ///< the reader settings given, for their check
  bool presetNameGiven = false;
};

struct OptionSpec
{
  std::vector<std::string> names; ///< aliases, "-i" and "--input"; the first short ones
  std::string argument;           ///< the value's form, "FILE"; empty for a flag
  std::string help;               ///< wrapped by PrintUsage
  /// Parses value (empty for a flag) into the state; `option` is the name
  /// as given, for error messages.
  std::function<void(ParseState& state, const std::string& option, const std::string& value)>
    action;
};

/// Options under one heading of --help; `note` follows them.
struct OptionGroup
{
  std::string heading;
  std::vector<OptionSpec> options;
  std::string note;
};

const std::vector<OptionGroup>& OptionTable();

/// The entry named `name`, or nullptr.
const OptionSpec* FindOption(const std::string& name);
}

#endif
