// The triangles of one grid, addressed by a sequential ID (thesis 3.1.1).
#pragma once

#include "slv/Types.h"

#include <vector>

namespace slv
{

/// A grid's triangles by ID. Structured grids derive a triangle from its ID
/// (thesis ch. 3, the "vertices for a given polygon ID" algorithm), so they
/// keep no triangle list; unstructured grids keep an explicit one.
class FaceSet
{
public:
  virtual ~FaceSet() = default;
  /// Size of the ID space; some IDs may name no triangle (blanked cells).
  virtual std::size_t size() const = 0;
  /// Fills `f` and returns true when ID `id` names a triangle.
  virtual bool face(std::size_t id, Face& f) const = 0;
};

/// Explicit triangle list, built by UnstructuredFaces.
class ExplicitFaceSet final : public FaceSet
{
public:
  explicit ExplicitFaceSet(std::vector<Face> faces)
    : Faces(std::move(faces))
  {
  }
  std::size_t size() const override { return Faces.size(); }
  bool face(std::size_t id, Face& f) const override
  {
    f = Faces[id];
    return true;
  }
  const std::vector<Face>& faces() const { return Faces; }

private:
  std::vector<Face> Faces;
};

} // namespace slv
