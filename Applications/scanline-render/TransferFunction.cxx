#include "TransferFunction.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtk_jsoncpp.h>

#include <vtksys/FStream.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace scanline
{
namespace
{
std::vector<std::array<double, 4>> ReadQuads(
  const Json::Value& preset, const char* key, const std::string& where, bool colors)
{
  std::vector<std::array<double, 4>> out;
  const Json::Value& v = preset[key];
  if (!v.isArray() || v.empty() || v.size() % 4 != 0)
  {
    throw UsageError(where + ": \"" + key + "\" must be a non-empty array of 4-tuples");
  }
  for (Json::ArrayIndex i = 0; i < v.size(); i += 4)
  {
    std::array<double, 4> q;
    for (Json::ArrayIndex c = 0; c < 4; ++c)
    {
      if (!v[i + c].isNumeric())
      {
        throw UsageError(where + ": \"" + key + "\" holds a value that is not a number");
      }
      q[c] = v[i + c].asDouble();
      if (!std::isfinite(q[c]))
      {
        throw UsageError(where + ": \"" + key + "\" holds a value that is not finite");
      }
    }
    if (colors && (q[1] < 0 || q[1] > 1 || q[2] < 0 || q[2] > 1 || q[3] < 0 || q[3] > 1))
    {
      throw UsageError(where + ": \"" + key + "\" colour components must be in [0,1]");
    }
    if (!colors && (q[1] < 0 || q[1] > 1))
    {
      throw UsageError(where + ": \"" + key + "\" opacities must be in [0,1]");
    }
    out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(),
    [](const std::array<double, 4>& a, const std::array<double, 4>& b) { return a[0] < b[0]; });
  return out;
}

// Maps the points' x values from their own range onto [lo, hi] the way
// ParaView's vtkSMTransferFunctionProxy::ApplyPreset does (log-space
// presets are normalized in log space, the result is linear).
void Rescale(std::vector<std::array<double, 4>>& points, bool logSpace, double lo, double hi)
{
  if (points.empty())
  {
    return;
  }
  if (logSpace && (points.front()[0] <= 0 || points.back()[0] <= 0))
  {
    logSpace = false;
  }
  auto t = [logSpace](double x) { return logSpace ? std::log10(x) : x; };
  const double a = t(points.front()[0]);
  const double b = t(points.back()[0]);
  for (auto& p : points)
  {
    const double u = b > a ? (t(p[0]) - a) / (b - a) : (points.size() == 1 ? 0.5 : 0.0);
    p[0] = lo + u * (hi - lo);
  }
  if (points.size() > 1 && !(b > a))
  {
    points.back()[0] = hi;
  }
}

void SetColorSpace(vtkColorTransferFunction* color, const std::string& space)
{
  std::string s = space;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s.empty() || s == "rgb")
  {
    color->SetColorSpaceToRGB();
  }
  else if (s == "hsv")
  {
    color->SetColorSpaceToHSV();
  }
  else if (s == "lab")
  {
    color->SetColorSpaceToLab();
  }
  else if (s == "lab/ciede2000" || s == "ciede2000")
  {
    color->SetColorSpaceToLabCIEDE2000();
  }
  else if (s == "diverging")
  {
    color->SetColorSpaceToDiverging();
  }
  else if (s == "step")
  {
    color->SetColorSpaceToStep();
  }
  else
  {
    std::cerr << "scanline-render: warning: unknown preset ColorSpace '" << space
              << "', using RGB\n";
    color->SetColorSpaceToRGB();
  }
}
}

//------------------------------------------------------------------------------
Preset ReadPreset(const std::string& file, const std::string& name)
{
  if (!vtksys::SystemTools::FileExists(file) || vtksys::SystemTools::FileIsDirectory(file))
  {
    throw UsageError("cannot open preset file '" + file + "': no such file");
  }
  vtksys::ifstream in(file.c_str(), std::ios::in | std::ios::binary);
  if (!in)
  {
    throw UsageError("cannot open preset file '" + file + "'");
  }
  Json::Value root;
  Json::CharReaderBuilder builder;
  std::string errors;
  if (!Json::parseFromStream(builder, in, &root, &errors))
  {
    throw UsageError("preset file '" + file + "' is not valid JSON: " + errors);
  }

  // A ParaView preset file is an array of presets; accept a single object too.
  std::vector<const Json::Value*> presets;
  if (root.isArray())
  {
    for (const auto& p : root)
    {
      if (p.isObject())
      {
        presets.push_back(&p);
      }
    }
  }
  else if (root.isObject())
  {
    presets.push_back(&root);
  }
  if (presets.empty())
  {
    throw UsageError("preset file '" + file + "' holds no preset objects");
  }

  const Json::Value* chosen = nullptr;
  if (name.empty())
  {
    for (const Json::Value* p : presets)
    {
      if (p->isMember("RGBPoints"))
      {
        chosen = p;
        break;
      }
    }
    if (!chosen)
    {
      throw UsageError("preset file '" + file + "' holds no preset with \"RGBPoints\"");
    }
  }
  else
  {
    std::string names;
    for (const Json::Value* p : presets)
    {
      const std::string n = (*p)["Name"].isString() ? (*p)["Name"].asString() : std::string();
      if (n == name)
      {
        chosen = p;
        break;
      }
      names += (names.empty() ? "" : ", ") + ("'" + n + "'");
    }
    if (!chosen)
    {
      throw UsageError("no preset named '" + name + "' in '" + file + "' (it has " + names + ")");
    }
  }

  const Json::Value& p = *chosen;
  Preset preset;
  preset.name = p["Name"].isString() ? p["Name"].asString() : std::string();
  const std::string where = "preset '" + preset.name + "' in '" + file + "'";
  if (!p.isMember("RGBPoints"))
  {
    throw UsageError(
      where + " has no \"RGBPoints\"" +
      (p.isMember("IndexedColors") ? " (indexed/categorical presets are not supported)" : ""));
  }
  preset.rgb = ReadQuads(p, "RGBPoints", where, true);
  if (p.isMember("Points"))
  {
    preset.opacity = ReadQuads(p, "Points", where, false);
  }
  if (p["ColorSpace"].isString())
  {
    preset.colorSpace = p["ColorSpace"].asString();
  }
  const Json::Value& nan = p["NanColor"];
  if (nan.isArray() && nan.size() >= 3 && nan[0].isNumeric() && nan[1].isNumeric() &&
      nan[2].isNumeric())
  {
    preset.nanColor = { nan[0].asDouble(), nan[1].asDouble(), nan[2].asDouble() };
    preset.hasNanColor = true;
  }
  preset.useLogScale = p["UseLogScale"].isBool() && p["UseLogScale"].asBool();
  preset.absoluteRange = p["AbsoluteRange"].isBool() && p["AbsoluteRange"].asBool();
  return preset;
}

//------------------------------------------------------------------------------
TransferFunctionInfo BuildTransferFunction(const Options& options, std::array<double, 2> range,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  TransferFunctionInfo info;
  info.range = range;
  const double lo = range[0], hi = range[1];
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();

  Preset preset;
  const bool havePreset = !options.presetFile.empty();
  if (havePreset)
  {
    preset = ReadPreset(options.presetFile, options.presetName);
    if (!preset.absoluteRange)
    {
      Rescale(preset.rgb, preset.useLogScale, lo, hi);
      Rescale(preset.opacity, preset.useLogScale, lo, hi);
    }
  }

  // Colours: explicit, preset or ParaView's "Cool to Warm".
  if (!options.colorPoints.empty())
  {
    color->SetColorSpaceToRGB();
    for (const auto& c : options.colorPoints)
    {
      color->AddRGBPoint(c[0], c[1], c[2], c[3]);
    }
    info.colorSource = "explicit";
  }
  else if (havePreset)
  {
    SetColorSpace(color, preset.colorSpace);
    for (const auto& c : preset.rgb)
    {
      color->AddRGBPoint(c[0], c[1], c[2], c[3]);
    }
    if (preset.hasNanColor)
    {
      color->SetNanColor(preset.nanColor[0], preset.nanColor[1], preset.nanColor[2]);
    }
    info.colorSource = "preset";
  }
  else
  {
    color->SetColorSpaceToDiverging();
    color->AddRGBPoint(lo, 0.231373, 0.298039, 0.752941);
    color->AddRGBPoint(0.5 * (lo + hi), 0.865003, 0.865003, 0.865003);
    color->AddRGBPoint(hi, 0.705882, 0.0156863, 0.14902);
    info.colorSource = "default";
  }

  // Opacities: explicit, preset or a linear ramp 0..1 over the range.
  if (!options.opacityPoints.empty())
  {
    for (const auto& o : options.opacityPoints)
    {
      opacity->AddPoint(o[0], o[1]);
    }
    info.opacitySource = "explicit";
  }
  else if (havePreset && !preset.opacity.empty())
  {
    for (const auto& o : preset.opacity)
    {
      opacity->AddPoint(
        o[0], o[1], std::min(std::max(o[2], 0.0), 1.0), std::min(std::max(o[3], 0.0), 1.0));
    }
    info.opacitySource = "preset";
  }
  else
  {
    // With the default unit distance (bounds diagonal / 100) a ramp to 1
    // makes almost any dataset an opaque shell; DefaultMaxOpacity keeps the
    // default picture translucent.
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(hi, DefaultMaxOpacity);
    info.opacitySource = "default";
  }
  return info;
}
}
