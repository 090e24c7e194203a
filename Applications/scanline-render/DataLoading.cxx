#include "DataLoading.h"

#include "Diagnostics.h"
#include "vtkScanlineOverlapSource.h"
#include "vtkScanlineShuttleSource.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeRange.h>
#include <vtkDataSet.h>
#include <vtkExodusIIReader.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkMath.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <vtksys/FStream.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <utility>

namespace scanline
{
namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& file)
{
  return Lower(vtksys::SystemTools::GetFilenameLastExtension(file));
}

void CheckReadable(const std::string& file, const char* what)
{
  if (!vtksys::SystemTools::FileExists(file))
  {
    throw UsageError(std::string("cannot open ") + what + " '" + file + "': no such file");
  }
  if (vtksys::SystemTools::FileIsDirectory(file))
  {
    throw UsageError(std::string("cannot open ") + what + " '" + file + "': it is a directory");
  }
  if (!vtksys::SystemTools::TestFileAccess(file, vtksys::TEST_FILE_READ))
  {
    throw UsageError(std::string("cannot open ") + what + " '" + file + "': permission denied");
  }
}

// Runs reader->Update() and turns VTK errors into one UsageError.
void RunReader(vtkAlgorithm* reader, const std::string& what)
{
  TakeVtkErrors(); // forget earlier ones
  TakeVtkWarnings();
  SetEchoVtkMessages(false);
  BeginCrashGuard("cannot read " + what);
  reader->Update();
  EndCrashGuard();
  SetEchoVtkMessages(true);
  auto errors = TakeVtkErrors();
  // The legacy readers report truncated or malformed data as warnings only.
  for (const auto& w : TakeVtkWarnings())
  {
    if (w.find("Error reading") != std::string::npos ||
        w.find("Premature EOF") != std::string::npos ||
        w.find("Possible mismatch") != std::string::npos)
    {
      errors.push_back(w);
    }
    else
    {
      std::cerr << "scanline-render: warning: while reading " << what << ": " << w << "\n";
    }
  }
  // The pipeline's "Algorithm ... returned failure for request" (with the
  // whole request printed) only repeats that the reader failed.
  auto isPipelineEcho = [](const std::string& e)
  { return e.find("returned failure for request") != std::string::npos; };
  if (std::any_of(
        errors.begin(), errors.end(), [&](const std::string& e) { return !isPipelineEcho(e); }))
  {
    errors.erase(std::remove_if(errors.begin(), errors.end(), isPipelineEcho), errors.end());
  }
  for (auto& e : errors)
  {
    if (isPipelineEcho(e))
    {
      e = e.substr(0, e.find('\n'));
    }
  }
  if (!errors.empty())
  {
    std::ostringstream os;
    os << "cannot read " << what << ":";
    const std::size_t shown = std::min<std::size_t>(errors.size(), 4);
    for (std::size_t i = 0; i < shown; ++i)
    {
      os << "\n  " << errors[i];
    }
    if (errors.size() > shown)
    {
      os << "\n  (" << errors.size() - shown << " more VTK errors)";
    }
    throw UsageError(os.str());
  }
}

// Calls f on every non-empty vtkDataSet of data (itself or its leaves).
void ForEachDataSet(vtkDataObject* data, const std::function<void(vtkDataSet*)>& f)
{
  auto visit = [&](vtkDataObject* object)
  {
    auto* ds = vtkDataSet::SafeDownCast(object);
    if (ds && ds->GetNumberOfPoints() > 0)
    {
      f(ds);
    }
  };
  if (auto* tree = vtkDataObjectTree::SafeDownCast(data))
  {
    // The leaves in order, empty nodes skipped: the trees the mapper renders.
    // The options are spelled out: VTK 9.2's range visits only the top-level
    // children, empty ones included, by default.
    using Opts = vtk::DataObjectTreeOptions;
    for (vtkDataObject* leaf :
      vtk::Range(tree, Opts::SkipEmptyNodes | Opts::VisitOnlyLeaves | Opts::TraverseSubTree))
    {
      visit(leaf);
    }
    return;
  }
  visit(data);
}

vtkSmartPointer<vtkDataObject> ReadDemo(const Options& options)
{
  if (options.demo == "shuttle")
  {
    // Nine overset grids; "Density" is the active (default) point array.
    vtkNew<vtkScanlineShuttleSource> shuttle;
    shuttle->SetScale(options.demoScale);
    RunReader(shuttle, "the demo scene");
    return shuttle->GetOutputDataObject(0);
  }
  vtkNew<vtkScanlineOverlapSource> source;
  source->SetMode(options.demo == "single" ? vtkScanlineOverlapSource::SINGLE
                                           : vtkScanlineOverlapSource::OVERLAP);
  source->SetResolution(options.demoResolution);
  source->SetEmbeddedSurface(options.demoSurface);
  RunReader(source, "the demo scene");
  return source->GetOutputDataObject(0);
}

vtkSmartPointer<vtkDataObject> ReadPlot3D(const Plot3DOptions& p)
{
  CheckReadable(p.xyzFile, "PLOT3D grid file");
  CheckReadable(p.qFile, "PLOT3D solution file");
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->SetXYZFileName(p.xyzFile.c_str());
  reader->SetQFileName(p.qFile.c_str());
  if (p.binary)
  {
    reader->SetBinaryFile(*p.binary);
  }
  if (p.multiGrid)
  {
    reader->SetMultiGrid(*p.multiGrid);
  }
  if (p.byteCount)
  {
    reader->SetHasByteCount(*p.byteCount);
  }
  if (p.iBlanking)
  {
    reader->SetIBlanking(*p.iBlanking);
  }
  if (p.doublePrecision)
  {
    reader->SetDoublePrecision(*p.doublePrecision);
  }
  if (p.autoDetect)
  {
    reader->SetAutoDetectFormat(*p.autoDetect);
  }
  if (p.littleEndian)
  {
    if (*p.littleEndian)
    {
      reader->SetByteOrderToLittleEndian();
    }
    else
    {
      reader->SetByteOrderToBigEndian();
    }
  }
  if (p.function)
  {
    reader->SetScalarFunctionNumber(*p.function);
  }
  RunReader(reader, "PLOT3D files '" + p.xyzFile + "' / '" + p.qFile + "'");
  return reader->GetOutputDataObject(0);
}

vtkSmartPointer<vtkDataObject> ReadExodus(const std::string& file)
{
  // Exodus II files are NetCDF (classic "CDF\1", "CDF\2", "CDF\5") or
  // NetCDF-4/HDF5 files; checking the magic number first keeps the Exodus
  // library's own messages about foreign files off stderr.
  {
    vtksys::ifstream in(file.c_str(), std::ios::in | std::ios::binary);
    char magic[8] = { 0 };
    in.read(magic, sizeof(magic));
    const bool netcdf = in.gcount() >= 4 && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F' &&
                        (magic[3] == 1 || magic[3] == 2 || magic[3] == 5);
    const bool hdf5 = in.gcount() == 8 && std::string(magic, 8) == "\x89HDF\r\n\x1a\n";
    if (!netcdf && !hdf5)
    {
      throw UsageError("cannot read '" + file + "': not an Exodus II (NetCDF/HDF5) file");
    }
  }
  vtkNew<vtkExodusIIReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    throw UsageError("cannot read '" + file + "': not an Exodus II file");
  }
  reader->SetFileName(file.c_str());
  TakeVtkErrors();
  SetEchoVtkMessages(false);
  BeginCrashGuard("cannot read '" + file + "'");
  reader->UpdateInformation();
  EndCrashGuard();
  SetEchoVtkMessages(true);
  const auto errors = TakeVtkErrors();
  if (!errors.empty())
  {
    throw UsageError("cannot read '" + file + "': " + errors.front());
  }
  for (int i = 0; i < reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK); ++i)
  {
    reader->SetObjectStatus(vtkExodusIIReader::ELEM_BLOCK, i, 1);
  }
  reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
  reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
  RunReader(reader, "'" + file + "'");
  return reader->GetOutputDataObject(0);
}

vtkSmartPointer<vtkDataObject> ReadFile(const std::string& file)
{
  CheckReadable(file, "input file");
  const std::string ext = Extension(file);
  static const std::set<std::string> xml = { ".vtm", ".vtmb", ".vtu", ".vts", ".vti", ".vtr",
    ".vtp", ".vthb", ".vtpc", ".vtpd", ".pvtu", ".pvts", ".pvti", ".pvtr", ".pvtp" };
  static const std::set<std::string> exodus = { ".ex2", ".exo", ".e", ".exii", ".g", ".gen" };

  if (xml.count(ext))
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(file.c_str());
    RunReader(reader, "'" + file + "'");
    return reader->GetOutputDataObject(0);
  }
  if (ext == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(file.c_str());
    reader->ReadAllScalarsOn();
    reader->ReadAllVectorsOn();
    reader->ReadAllFieldsOn();
    RunReader(reader, "'" + file + "'");
    return reader->GetOutputDataObject(0);
  }
  if (exodus.count(ext))
  {
    return ReadExodus(file);
  }
  throw UsageError(
    "cannot read '" + file + "': unknown file type '" + ext +
    "' (expected .vtm .vtu .vts .vti .vtr .vtp .vtk .ex2 .exo .e, or --xyz/--q for PLOT3D)");
}

bool IsBookkeepingArray(const char* name)
{
  static const std::set<std::string> skip = { "vtkGhostType", "vtkValidPointMask",
    "vtkOriginalPointIds", "vtkOriginalCellIds", "GlobalNodeId", "PedigreeNodeId",
    "GlobalElementId", "PedigreeElementId", "ObjectId", "IBlank", "BlockId" };
  return name && skip.count(name);
}

// Usable array names of the given association across the leaves.
struct ArrayCandidates
{
  std::string active; ///< the active scalars
  std::string scalar; ///< the first single-component array
  std::string any;    ///< the first array
};

ArrayCandidates FindArrays(vtkDataObject* data, bool cell)
{
  ArrayCandidates c;
  ForEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      vtkDataSetAttributes* attrs =
        cell ? static_cast<vtkDataSetAttributes*>(ds->GetCellData()) : ds->GetPointData();
      vtkDataArray* s = attrs->GetScalars();
      if (c.active.empty() && s && s->GetName() && !IsBookkeepingArray(s->GetName()))
      {
        c.active = s->GetName();
      }
      for (int i = 0; i < attrs->GetNumberOfArrays(); ++i)
      {
        vtkDataArray* a = attrs->GetArray(i); // numeric arrays only
        if (!a || !a->GetName() || IsBookkeepingArray(a->GetName()))
        {
          continue;
        }
        if (c.scalar.empty() && a->GetNumberOfComponents() == 1)
        {
          c.scalar = a->GetName();
        }
        if (c.any.empty())
        {
          c.any = a->GetName();
        }
      }
    });
  return c;
}

// Default array: active point scalars, a single-component point array,
// active cell scalars, a single-component cell array, then any point or
// cell array (the mapper renders component 0 of a vector).
void FindDefaultArray(vtkDataObject* data, std::string& name, bool& cell)
{
  const ArrayCandidates p = FindArrays(data, false);
  const ArrayCandidates c = FindArrays(data, true);
  const std::pair<const std::string*, bool> order[] = { { &p.active, false }, { &p.scalar, false },
    { &c.active, true }, { &c.scalar, true }, { &p.any, false }, { &c.any, true } };
  for (const auto& candidate : order)
  {
    if (!candidate.first->empty())
    {
      name = *candidate.first;
      cell = candidate.second;
      return;
    }
  }
  name.clear();
}

std::string ListArrays(vtkDataObject* data)
{
  std::set<std::string> points, cells;
  ForEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      for (int i = 0; i < ds->GetPointData()->GetNumberOfArrays(); ++i)
      {
        if (ds->GetPointData()->GetArrayName(i))
        {
          points.insert(ds->GetPointData()->GetArrayName(i));
        }
      }
      for (int i = 0; i < ds->GetCellData()->GetNumberOfArrays(); ++i)
      {
        if (ds->GetCellData()->GetArrayName(i))
        {
          cells.insert(ds->GetCellData()->GetArrayName(i));
        }
      }
    });
  auto join = [](const std::set<std::string>& s)
  {
    std::string out;
    for (const auto& n : s)
    {
      out += (out.empty() ? "" : ", ") + n;
    }
    return out.empty() ? std::string("(none)") : out;
  };
  return "point arrays: " + join(points) + "; cell arrays: " + join(cells);
}
}

//------------------------------------------------------------------------------
LoadedData LoadData(const Options& options)
{
  LoadedData result;
  if (!options.demo.empty())
  {
    result.data = ReadDemo(options);
    result.description = "demo " + options.demo;
  }
  else if (!options.plot3d.xyzFile.empty())
  {
    result.data = ReadPlot3D(options.plot3d);
    result.description = options.plot3d.xyzFile;
  }
  else
  {
    result.data = ReadFile(options.inputFile);
    result.description = options.inputFile;
  }
  if (!result.data || CountDataSets(result.data) == 0)
  {
    throw UsageError("'" + result.description + "' holds no dataset with points");
  }
  return result;
}

//------------------------------------------------------------------------------
ScalarSelection SelectScalars(vtkDataObject* data, const Options& options)
{
  ScalarSelection sel;
  if (!options.arrayName.empty())
  {
    sel.name = options.arrayName;
    sel.cell = options.cellArray;
  }
  else
  {
    FindDefaultArray(data, sel.name, sel.cell);
    if (sel.name.empty())
    {
      throw UsageError(
        "the input has no numeric point or cell array to render (" + ListArrays(data) + ")");
    }
  }

  bool found = false;
  double range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  ForEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      vtkDataSetAttributes* attrs =
        sel.cell ? static_cast<vtkDataSetAttributes*>(ds->GetCellData()) : ds->GetPointData();
      vtkDataArray* a = attrs->GetArray(sel.name.c_str());
      if (!a)
      {
        return;
      }
      if (!found)
      {
        sel.components = a->GetNumberOfComponents();
      }
      found = true;
      double r[2];
      a->GetFiniteRange(r, 0);
      if (r[0] <= r[1])
      {
        range[0] = std::min(range[0], r[0]);
        range[1] = std::max(range[1], r[1]);
      }
    });
  if (!found)
  {
    throw UsageError(std::string("no ") + (sel.cell ? "cell" : "point") + " array named '" +
                     sel.name + "' in the input (" + ListArrays(data) + ")");
  }
  if (range[0] <= range[1])
  {
    sel.range = { range[0], range[1] };
    sel.rangeValid = true;
  }
  return sel;
}

//------------------------------------------------------------------------------
bool ComputeBounds(vtkDataObject* data, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  bool any = false;
  ForEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      double b[6];
      ds->GetBounds(b);
      if (!vtkMath::AreBoundsInitialized(b))
      {
        return;
      }
      if (!any)
      {
        std::copy(b, b + 6, bounds);
        any = true;
        return;
      }
      for (int d = 0; d < 3; ++d)
      {
        bounds[2 * d] = std::min(bounds[2 * d], b[2 * d]);
        bounds[2 * d + 1] = std::max(bounds[2 * d + 1], b[2 * d + 1]);
      }
    });
  return any;
}

//------------------------------------------------------------------------------
int CountDataSets(vtkDataObject* data)
{
  int n = 0;
  ForEachDataSet(data, [&](vtkDataSet*) { ++n; });
  return n;
}
}
