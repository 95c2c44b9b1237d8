#pragma once

#include <string>

class SoCallbackAction;
class SoNode;

namespace sinergia::geometry {

/// What loadInventorMesh does with a shape before Coin generates its triangles.
struct ShapeCheck {
    enum Response { Read, Skip, Refuse };
    Response response = Read;  ///< Skip: lines, points, markers (no triangles)
    std::string why;           ///< Refuse: the node type and what does not fit
};

/// Checks a shape's indices and counts against what it draws from at this point of the
/// traversal (the coordinates, normals and texture coordinates in `action`'s state, or its own
/// vertex property or VRML nodes). Coin itself does not: it would read past its arrays.
ShapeCheck checkShape(SoCallbackAction* action, const SoNode* shape);

}  // namespace sinergia::geometry
