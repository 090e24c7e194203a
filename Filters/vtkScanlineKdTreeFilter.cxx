#include "vtkScanlineKdTreeFilter.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkScanlineKdTreeBuilder.h"

vtkStandardNewMacro(vtkScanlineKdTreeFilter);

int vtkScanlineKdTreeFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  return 1;
}

int vtkScanlineKdTreeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!input || !output)
    return 0;
  output->ShallowCopy(input);
  vtkNew<vtkScanlineKdTreeBuilder> builder;
  builder->SetLeafThreshold(this->LeafThreshold);
  builder->SetMaxDepth(this->MaxDepth);
  builder->SetQuadSplit(this->QuadSplit);
  // Messages name this filter, not the helper.
  builder->SetDebug(this->GetDebug());
  const bool ok = builder->Attach(input, output);
  this->NumberOfNodes = builder->GetNumberOfNodes();
  this->NumberOfTriangles = builder->GetNumberOfTriangles();
  this->TreeDepth = builder->GetTreeDepth();
  this->NumberOfFields = builder->GetNumberOfFields();
  this->BuildTime = builder->GetBuildTime();
  if (ok)
    vtkDebugMacro(<< "k-d tree: " << this->NumberOfNodes << " nodes over "
                  << this->NumberOfTriangles << " triangles, depth " << this->TreeDepth << ", "
                  << this->NumberOfFields << " fields, " << this->BuildTime << " s");
  // Nothing to index is not a pipeline failure: the data pass through.
  return 1;
}

void vtkScanlineKdTreeFilter::SetQuadSplit(int n)
{
  const int v = n < 3 ? 2 : 4;
  if (v != this->QuadSplit)
  {
    this->QuadSplit = v;
    this->Modified();
  }
}

void vtkScanlineKdTreeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QuadSplit: " << this->QuadSplit << "\n";
  os << indent << "LeafThreshold: " << this->LeafThreshold << "\n";
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "NumberOfNodes: " << this->NumberOfNodes << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "TreeDepth: " << this->TreeDepth << "\n";
  os << indent << "NumberOfFields: " << this->NumberOfFields << "\n";
  os << indent << "BuildTime: " << this->BuildTime << "\n";
}
