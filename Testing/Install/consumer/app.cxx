// A plain VTK application built against an installed ScanlineVolume: no
// ParaView, no build tree. Renders the demo without a window and checks it.
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkScanlineOverlapSource.h>
#include <vtkScanlineVolumeMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <iostream>

int main()
{
  vtkNew<vtkScanlineOverlapSource> source;
  vtkNew<vtkScanlineVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 1);
  color->AddRGBPoint(1, 1, 0, 0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(1, 0.5);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->GetActiveCamera()->SetPosition(2, 1.5, 3);
  vtkNew<vtkImageData> image;
  if (!mapper->RenderToImage(renderer, volume, 40, 30, image))
    return 1;
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  double alpha = 0;
  for (vtkIdType k = 0; k < rgba->GetNumberOfTuples(); ++k)
    alpha += rgba->GetComponent(k, 3);
  std::cout << "alpha sum " << alpha << ", fragments " << mapper->GetLastFragmentCount() << "\n";
  return alpha > 10 ? 0 : 1;
}
