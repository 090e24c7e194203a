// The blocks an oracle renders, in the order that numbers them.
#ifndef OracleLeaves_h
#define OracleLeaves_h

#include <vector>

class vtkDataObject;

namespace slvoracle
{
/// A tree's leaves in depth-first order, empty nodes skipped; any other input alone;
/// nothing for nullptr.
std::vector<vtkDataObject*> Leaves(vtkDataObject* input);
}

#endif
