// Helpers shared by the VTK-level tests: scenes, cameras, renders, comparisons.
#pragma once

#include "vtkScanlineReference.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace slvt
{

/// Box [lo, hi] as an image with n points per axis and point scalars f.
inline vtkSmartPointer<vtkImageData> box(
  const double lo[3], const double hi[3], int n,
  const std::function<double(double, double, double)>& f = [](double, double, double)
  { return 1.0; },
  const char* name = "s")
{
  auto im = vtkSmartPointer<vtkImageData>::New();
  im->SetDimensions(n, n, n);
  im->SetOrigin(lo[0], lo[1], lo[2]);
  im->SetSpacing((hi[0] - lo[0]) / (n - 1), (hi[1] - lo[1]) / (n - 1), (hi[2] - lo[2]) / (n - 1));
  vtkNew<vtkDoubleArray> s;
  s->SetName(name);
  s->SetNumberOfTuples(im->GetNumberOfPoints());
  double p[3];
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    im->GetPoint(i, p);
    s->SetValue(i, f(p[0], p[1], p[2]));
  }
  im->GetPointData()->SetScalars(s);
  return im;
}

/// Property with constant colour and opacity alpha per unit distance over [lo, hi].
inline vtkSmartPointer<vtkVolumeProperty> constantProperty(
  double alpha, double lo = 0, double hi = 2)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(lo, 1, 0.5, 0.25);
  c->AddRGBPoint(hi, 1, 0.5, 0.25);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(lo, alpha);
  o->AddPoint(hi, alpha);
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(1.0);
  return prop;
}

/// A ramp property: colour and opacity vary over [lo, hi].
inline vtkSmartPointer<vtkVolumeProperty> rampProperty(
  double lo, double hi, double maxAlpha, double unit)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(lo, 0.1, 0.2, 1.0);
  c->AddRGBPoint(0.5 * (lo + hi), 0.2, 1.0, 0.3);
  c->AddRGBPoint(hi, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(lo, 0.0);
  o->AddPoint(hi, maxAlpha);
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(unit);
  return prop;
}

inline void orthoCamera(
  vtkCamera* cam, const double dir[3], const double up[3], double scale, const double focal[3])
{
  cam->SetParallelProjection(1);
  cam->SetParallelScale(scale);
  cam->SetFocalPoint(focal[0], focal[1], focal[2]);
  cam->SetPosition(focal[0] - 10 * dir[0], focal[1] - 10 * dir[1], focal[2] - 10 * dir[2]);
  cam->SetViewUp(up[0], up[1], up[2]);
}

/// Renders through the mapper (no window) and returns width*height*4 floats.
struct Render
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  std::vector<float> image;
  Render()
  {
    volume->SetMapper(mapper);
    mapper->SetEarlyTerminationOpacity(1.0);
    // The brute-force reference (Testing/Reference) integrates each interval
    // homogeneously, as the thesis (3.1.6): comparisons with it use that
    // method; tests of the other methods set theirs.
    mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::HOMOGENEOUS);
  }

  std::vector<float>& run(vtkDataObject* data, vtkVolumeProperty* prop, int w, int h)
  {
    mapper->SetInputDataObject(data);
    volume->SetProperty(prop);
    vtkNew<vtkImageData> out;
    image.clear();
    if (mapper->RenderToImage(renderer, volume, w, h, out))
    {
      auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
      image.assign(a->GetPointer(0), a->GetPointer(0) + 4 * w * h);
    }
    return image;
  }
};

inline double maxDiff(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size())
    return 1e30;
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    m = std::max(m, double(std::abs(a[k] - b[k])));
  return m;
}

inline double maxDiff(const std::vector<float>& a, const std::vector<double>& b)
{
  if (a.size() != b.size())
    return 1e30;
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

inline double rmsDiff(const std::vector<float>& a, const std::vector<double>& b)
{
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / std::max<std::size_t>(1, a.size()));
}

/// Counts error and warning events of an object (and keeps the last text).
struct MessageCounter : public vtkCommand
{
  static MessageCounter* New() { return new MessageCounter; }
  int errors = 0, warnings = 0;
  std::string text;
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? errors : warnings)++;
    if (data)
      text += static_cast<const char*>(data);
  }
};

} // namespace slvt
