#include "ScanlineReportScenes.h"

#include "vtkScanlineOverlapSource.h"
#include "vtkScanlineShuttleSource.h"

#include <vtkAppendFilter.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeRange.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkExtractCells.h>
#include <vtkIdList.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRenderer.h>
#include <vtkStructuredGrid.h>
#include <vtkTimerLog.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkVolumeProperty.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace slvscenes
{
std::string dataDir()
{
  const char* d = std::getenv("SCANLINE_DATA_DIR");
  return d && *d ? d : SCANLINE_DATA_DIR;
}

const std::vector<std::string>& names()
{
  static const std::vector<std::string> n{ "bluntfin", "combustor", "loxpost", "overlap", "can",
    "posttets" };
  return n;
}

double diagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

vtkSmartPointer<vtkMultiBlockDataSet> readPlot3D(
  const std::string& xyz, const std::string& q, bool iblanking)
{
  vtkNew<vtkMultiBlockPLOT3DReader> r;
  r->SetXYZFileName((dataDir() + "/" + xyz).c_str());
  r->SetQFileName((dataDir() + "/" + q).c_str());
  r->AutoDetectFormatOff();
  r->BinaryFileOn();
  r->MultiGridOff();
  r->HasByteCountOff();
  r->SetIBlanking(iblanking ? 1 : 0);
  r->SetByteOrderToBigEndian();
  r->TwoDimensionalGeometryOff();
  r->DoublePrecisionOff();
  r->SetScalarFunctionNumber(100);
  r->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> out = r->GetOutput();
  return out;
}

void forEachLeaf(vtkDataObject* d, const std::function<void(vtkDataSet*)>& f)
{
  if (auto* ds = vtkDataSet::SafeDownCast(d))
  {
    f(ds);
    return;
  }
  auto* tree = vtkDataObjectTree::SafeDownCast(d);
  if (!tree)
    return;
  // Leaves in order, empty nodes skipped: spelled out, as VTK 9.2's range
  // visits only the top-level children, empty ones included, by default.
  using Opts = vtk::DataObjectTreeOptions;
  for (vtkDataObject* leaf :
    vtk::Range(tree, Opts::SkipEmptyNodes | Opts::VisitOnlyLeaves | Opts::TraverseSubTree))
    if (auto* ds = vtkDataSet::SafeDownCast(leaf))
      f(ds);
}

void buildTets(Scene& s)
{
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOff();
  forEachLeaf(s.data,
    [&](vtkDataSet* ds)
    {
      vtkDataArray* ib = ds->GetPointData()->GetArray("IBlank");
      auto* sg = vtkStructuredGrid::SafeDownCast(ds);
      vtkNew<vtkIdList> keep;
      vtkNew<vtkIdList> pts;
      for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
      {
        if (sg && !sg->IsCellVisible(c))
          continue;
        bool present = true;
        if (ib)
        {
          ds->GetCellPoints(c, pts);
          for (vtkIdType k = 0; k < pts->GetNumberOfIds() && present; ++k)
            present = ib->GetComponent(pts->GetId(k), 0) > 0;
        }
        if (present)
          keep->InsertNextId(c);
      }
      vtkNew<vtkExtractCells> extract;
      extract->SetInputData(ds);
      extract->SetCellList(keep);
      extract->Update();
      auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
      ug->ShallowCopy(extract->GetOutput());
      ug->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      ug->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      append->AddInputData(ug);
    });
  vtkNew<vtkDataSetTriangleFilter> tri;
  tri->SetInputConnection(append->GetOutputPort());
  tri->TetrahedraOnlyOn();
  tri->Update();
  s.tets = tri->GetOutput();
  if (s.cellData)
    s.tets->GetCellData()->SetActiveScalars(s.array.c_str());
  else
    s.tets->GetPointData()->SetActiveScalars(s.array.c_str());
  t->StopTimer();
  s.tetsSeconds = t->GetElapsedTime();
}

vtkSmartPointer<vtkUnstructuredGrid> undisplaced(vtkUnstructuredGrid* ug, const char* array)
{
  vtkDataArray* displ = ug ? ug->GetPointData()->GetArray(array) : nullptr;
  if (!displ || displ->GetNumberOfComponents() < 3 || !ug->GetPoints())
    return nullptr;
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->DeepCopy(ug);
  vtkPoints* pts = out->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
      p[a] -= displ->GetComponent(i, a);
    pts->SetPoint(i, p);
  }
  pts->Modified();
  return out;
}

bool loadScene(const std::string& name, Scene& s)
{
  s.name = name;
  if (name == "bluntfin" || name == "combustor" || name == "loxpost")
  {
    const bool lox = name == "loxpost";
    const std::string dir =
      lox ? "lox_post/post" : (name == "bluntfin" ? "bluntfin/bluntfin" : "combustor/comb");
    s.data = readPlot3D(dir + "xyz.bin", dir + "q.bin", lox);
    // The LOX post's Density is 1.0 everywhere (data README): show its
    // stagnation energy.
    s.array = lox ? "StagnationEnergy" : "Density";
    s.what =
      lox ? "LOX post (PLOT3D, IBLANK honoured), StagnationEnergy" : name + " (PLOT3D), Density";
  }
  else if (name == "overlap")
  {
    vtkNew<vtkScanlineOverlapSource> src;
    src->Update();
    s.data = src->GetOutput();
    s.array = "Field";
    s.what = "overlapping demo grids (3 intersecting curvilinear blocks), Field";
  }
  else if (name == "tiny")
  {
    // The benchmarks' smoke scene: the overlap demo at 5 points per edge.
    vtkNew<vtkScanlineOverlapSource> src;
    src->SetResolution(5);
    src->Update();
    s.data = src->GetOutput();
    s.array = "Field";
    s.what = "overlapping demo grids at resolution 5 (smoke runs)";
  }
  else if (name.rfind("shuttle", 0) == 0)
  {
    // The thesis's Table 4.1 dimensions (941,159 points), or shuttleN (N in
    // 2..40) with every grid dimension times N^(1/3): about N times the
    // points (shuttle10 is the report's 10x shuttle; the others are the
    // growth runs' steps).
    const std::string tail = name.substr(7);
    const int times = tail.empty() ? 1 : std::atoi(tail.c_str());
    if (times < 1 || times > 40 || (!tail.empty() && std::to_string(times) != tail))
      return false;
    vtkNew<vtkScanlineShuttleSource> src;
    src->SetScale(std::cbrt(double(times)));
    src->Update();
    s.data = src->GetOutputDataObject(0);
    s.array = "Density";
    s.azimuth = -35;
    s.elevation = 25;
    s.what = times == 1
               ? "synthetic shuttle (9 intersecting curvilinear grids, thesis Table 4.1), Density"
               : "synthetic shuttle with every grid dimension x " + tail + "^(1/3), Density";
  }
  else if (name == "can")
  {
    // The crushed can folds over itself (see TestRealData): the undeformed
    // can (points - DISPL) is a valid hexahedral shell; EQPS is cell data.
    vtkNew<vtkXMLUnstructuredGridReader> r;
    r->SetFileName((dataDir() + "/can/can.vtu").c_str());
    vtkObject::GlobalWarningDisplayOff(); // Exodus information keys, unused
    r->Update();
    vtkObject::GlobalWarningDisplayOn();
    auto ug = undisplaced(r->GetOutput(), "DISPL");
    if (!ug || !ug->GetCellData()->GetArray("EQPS"))
      return false;
    s.data = ug;
    s.array = "EQPS";
    s.cellData = true;
    s.elevation = 25;
    s.what = "can.vtu undeformed (hexahedra), EQPS cell data";
  }
  else if (name == "posttets")
  {
    vtkNew<vtkUnstructuredGridReader> r;
    r->SetFileName((dataDir() + "/post_tets/post.vtk").c_str());
    r->Update();
    s.data = r->GetOutput();
    s.array = "Pressure";
    s.elevation = 35;
    s.what = "post_tets (tetrahedra), Pressure";
  }
  else
    return false;

  bool first = true;
  std::vector<double> values;
  forEachLeaf(s.data,
    [&](vtkDataSet* ds)
    {
      vtkDataArray* a = s.cellData ? ds->GetCellData()->GetArray(s.array.c_str())
                                   : ds->GetPointData()->GetArray(s.array.c_str());
      if (!a || ds->GetNumberOfCells() == 0)
        return;
      for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
        values.push_back(a->GetComponent(k, 0));
      double r[2], b[6];
      a->GetRange(r, 0);
      ds->GetBounds(b);
      if (first)
      {
        std::copy(r, r + 2, s.range);
        std::copy(b, b + 6, s.bounds);
        first = false;
        return;
      }
      s.range[0] = std::min(s.range[0], r[0]);
      s.range[1] = std::max(s.range[1], r[1]);
      for (int k = 0; k < 3; ++k)
      {
        s.bounds[2 * k] = std::min(s.bounds[2 * k], b[2 * k]);
        s.bounds[2 * k + 1] = std::max(s.bounds[2 * k + 1], b[2 * k + 1]);
      }
    });
  if (!values.empty())
  {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    s.median = values[values.size() / 2];
  }
  return !first;
}

vtkSmartPointer<vtkVolumeProperty> transferFunction(const Scene& s, const std::string& kind)
{
  const double lo = s.range[0], hi = s.range[1], w = hi - lo;
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  vtkNew<vtkPiecewiseFunction> o;
  if (kind == "smooth")
  {
    c->AddRGBPoint(lo, 0.231373, 0.298039, 0.752941);
    c->AddRGBPoint(lo + 0.5 * w, 0.865003, 0.865003, 0.865003);
    c->AddRGBPoint(hi, 0.705882, 0.0156863, 0.14902);
    c->SetColorSpaceToRGB();
    o->AddPoint(lo, 0.0);
    o->AddPoint(hi, 0.3);
  }
  else
  {
    const double m = std::clamp(s.median, lo + 0.03 * w, hi - 0.03 * w);
    c->AddRGBPoint(lo, 0.1, 0.2, 1.0);
    c->AddRGBPoint(m - 0.02 * w, 0.2, 1.0, 0.3);
    c->AddRGBPoint(m + 0.02 * w, 1.0, 0.3, 0.1);
    c->AddRGBPoint(hi, 1.0, 1.0, 1.0);
    c->SetColorSpaceToRGB();
    o->AddPoint(lo, 0.01);
    o->AddPoint(m - 0.02 * w, 0.01);
    o->AddPoint(m, 0.9);
    o->AddPoint(m + 0.02 * w, 0.01);
    o->AddPoint(hi, 0.01);
  }
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(diagonal(s.bounds) / 20);
  prop->SetInterpolationTypeToLinear();
  return prop;
}

void frameScene(const Scene& s, vtkCamera* out)
{
  vtkNew<vtkRenderer> framing;
  vtkCamera* cam = framing->GetActiveCamera();
  cam->SetPosition(0, 0, 1);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  framing->ResetCamera(const_cast<double*>(s.bounds));
  cam->Azimuth(s.azimuth);
  cam->Elevation(s.elevation);
  cam->OrthogonalizeViewUp();
  cam->Zoom(1.3);
  framing->ResetCameraClippingRange(const_cast<double*>(s.bounds));
  out->DeepCopy(cam);
}

vtkSmartPointer<vtkStructuredGrid> reverseI(vtkStructuredGrid* g)
{
  int d[3];
  g->GetDimensions(d);
  auto out = vtkSmartPointer<vtkStructuredGrid>::New();
  out->SetDimensions(d);
  vtkNew<vtkPoints> pts;
  pts->SetDataType(g->GetPoints()->GetDataType());
  pts->SetNumberOfPoints(g->GetNumberOfPoints());
  out->GetPointData()->CopyAllocate(g->GetPointData(), g->GetNumberOfPoints());
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const vtkIdType to = (vtkIdType(k) * d[1] + j) * d[0] + i;
        const vtkIdType from = (vtkIdType(k) * d[1] + j) * d[0] + (d[0] - 1 - i);
        pts->SetPoint(to, g->GetPoint(from));
        out->GetPointData()->CopyData(g->GetPointData(), from, to);
      }
  out->SetPoints(pts);
  return out;
}

} // namespace slvscenes
