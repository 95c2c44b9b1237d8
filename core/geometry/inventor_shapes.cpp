// What Coin3D would read past the end of: a shape's indices and counts against the coordinates,
// normals and texture coordinates it draws from. Coin trusts its input: a coordIndex beyond the
// points, a FaceSet that uses more vertices than there are, or a VRML IndexedFaceSet without its
// Coordinate node make it read past its arrays or through a null node (found by fuzz_inventor).

#include "core/geometry/inventor_shapes.h"

#include "core/common/input_limits.h"

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/fields/SoMFInt32.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoIndexedLineSet.h>
#include <Inventor/nodes/SoIndexedMarkerSet.h>
#include <Inventor/nodes/SoIndexedNurbsCurve.h>
#include <Inventor/nodes/SoIndexedNurbsSurface.h>
#include <Inventor/nodes/SoIndexedPointSet.h>
#include <Inventor/nodes/SoIndexedTriangleStripSet.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMarkerSet.h>
#include <Inventor/nodes/SoNurbsCurve.h>
#include <Inventor/nodes/SoNurbsSurface.h>
#include <Inventor/nodes/SoPointSet.h>
#include <Inventor/nodes/SoQuadMesh.h>
#include <Inventor/nodes/SoTriangleStripSet.h>
#include <Inventor/nodes/SoVertexProperty.h>
#include <Inventor/nodes/SoVertexShape.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLElevationGrid.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedFaceSet.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedLineSet.h>
#include <Inventor/VRMLnodes/SoVRMLNormal.h>
#include <Inventor/VRMLnodes/SoVRMLPointSet.h>
#include <Inventor/VRMLnodes/SoVRMLTextureCoordinate.h>

#include <algorithm>
#include <string>

namespace sinergia::geometry {
namespace {

bool isA(const SoNode* node, SoType type) { return node && node->isOfType(type); }

/// The polygons (or strips) of an index list: runs separated by -1; `entries` counts the
/// indices that are not -1, `triangles` what fans or strips of them give (n - 2 for n).
struct Runs {
    long long runs = 0, entries = 0, triangles = 0;
};

Runs runsOf(const SoMFInt32& index)
{
    Runs r;
    long long length = 0;
    auto close = [&] {
        if (length > 0) {
            ++r.runs;
            r.triangles += std::max(0LL, length - 2);
        }
        length = 0;
    };
    for (int i = 0; i < index.getNum(); ++i) {
        if (index[i] < 0) close();
        else {
            ++length;
            ++r.entries;
        }
    }
    close();
    return r;
}

/// "" when every index is -1 or in [0, count), else what is wrong.
std::string indicesWithin(const SoMFInt32& index, long long count, const char* field, const char* of)
{
    for (int i = 0; i < index.getNum(); ++i)
        if (index[i] < -1 || index[i] >= count)
            return std::string(field) + "[" + std::to_string(i) + "] = " + std::to_string(index[i]) + " is not one of the " +
                   std::to_string(count) + " " + of;
    return {};
}

bool hasIndices(const SoMFInt32& index)
{
    for (int i = 0; i < index.getNum(); ++i)
        if (index[i] >= 0) return true;
    return false;
}

/// Normals of an Inventor shape: bound `binding`, `count` of them (0: Coin computes them). An
/// indexed binding reads them through normalIndex, or coordIndex per vertex without one; the
/// others (and a shape without indices) read one per vertex, face or part in order.
std::string normalsFit(int binding, long long count, const SoMFInt32* normalIndex, const SoMFInt32* coordIndex, long long vertices,
                       long long faces, long long parts)
{
    if (count == 0) return {};
    const bool indexed = binding == SoNormalBinding::PER_VERTEX_INDEXED || binding == SoNormalBinding::PER_FACE_INDEXED ||
                         binding == SoNormalBinding::PER_PART_INDEXED;
    if (indexed && normalIndex && hasIndices(*normalIndex)) return indicesWithin(*normalIndex, count, "normalIndex", "normals");
    long long need = 0;
    const char* what = "";
    switch (binding) {
    case SoNormalBinding::PER_VERTEX_INDEXED:
        if (coordIndex) return indicesWithin(*coordIndex, count, "coordIndex (the normals' indices too)", "normals");
        [[fallthrough]];
    case SoNormalBinding::PER_VERTEX:
        need = vertices, what = "vertices";
        break;
    case SoNormalBinding::PER_FACE_INDEXED:
    case SoNormalBinding::PER_FACE:
        need = faces, what = "faces";
        break;
    case SoNormalBinding::PER_PART_INDEXED:
    case SoNormalBinding::PER_PART:
        need = parts, what = "parts";
        break;
    default:
        return {};
    }
    return need <= count ? "" : std::to_string(need) + " " + what + ", " + std::to_string(count) + " normals";
}

/// What an Inventor vertex shape draws from: its own vertex property's arrays where it has them,
/// else the traversal state's.
struct Sources {
    long long coords = 0, normals = 0, texture = 0;
    int normalBinding = 0;
    std::string why;  ///< a vertexProperty that is no VertexProperty
};

Sources sourcesOf(SoCallbackAction* action, const SoVertexShape* shape)
{
    Sources out;
    const SoNode* node = shape->vertexProperty.getValue();
    if (node && !isA(node, SoVertexProperty::getClassTypeId())) {
        out.why = "vertexProperty is not a VertexProperty";
        return out;
    }
    const auto* vp = static_cast<const SoVertexProperty*>(node);
    out.coords = vp && vp->vertex.getNum() > 0 ? vp->vertex.getNum() : action->getNumCoordinates();
    const bool ownNormals = vp && vp->normal.getNum() > 0;
    out.normals = ownNormals ? vp->normal.getNum() : static_cast<long long>(action->getNumNormals());
    out.normalBinding = ownNormals ? vp->normalBinding.getValue() : int(action->getNormalBinding());
    out.texture = vp && vp->texCoord.getNum() > 0 ? vp->texCoord.getNum() : action->getNumTextureCoordinates();
    return out;
}

/// An Inventor indexed face or strip set.
std::string indexedFits(SoCallbackAction* action, const SoIndexedShape* shape, bool strips)
{
    const Sources from = sourcesOf(action, shape);
    if (!from.why.empty()) return from.why;
    if (std::string why = indicesWithin(shape->coordIndex, from.coords, "coordIndex", "coordinates"); !why.empty()) return why;
    const Runs runs = runsOf(shape->coordIndex);
    if (std::string why = normalsFit(from.normalBinding, from.normals, &shape->normalIndex, &shape->coordIndex, runs.entries,
                                     strips ? runs.triangles : runs.runs, runs.runs);
        !why.empty())
        return why;
    if (from.texture > 0) {
        const SoMFInt32& index = hasIndices(shape->textureCoordIndex) ? shape->textureCoordIndex : shape->coordIndex;
        if (std::string why = indicesWithin(index, from.texture, "textureCoordIndex", "texture coordinates"); !why.empty()) return why;
    }
    return {};
}

/// What a FaceSet's or TriangleStripSet's numVertices lists (or a QuadMesh's grid): the vertices,
/// faces (a strip's triangles) and parts; `rest` when the last entry is -1, one more face or strip
/// of the rest of the coordinates.
struct Listed {
    long long vertices = 0, faces = 0, parts = 0;
    bool rest = false;
};

/// "" or what is wrong in `why`.
Listed listedVertices(const SoMFInt32& numVertices, bool strips, std::string& why)
{
    Listed out;
    for (int i = 0; i < numVertices.getNum(); ++i) {
        const int n = numVertices[i];
        if (n == -1 && i == numVertices.getNum() - 1) {
            out.rest = true;
            break;
        }
        if (n < 3) {
            why = "numVertices[" + std::to_string(i) + "] = " + std::to_string(n) + " (at least 3)";
            return out;
        }
        out.vertices += n;
        out.faces += strips ? n - 2 : 1;
        ++out.parts;
        if (out.vertices > limits::kMaxMeshVertices) {
            why = "more than " + std::to_string(limits::kMaxMeshVertices) + " vertices (the limit)";
            return out;
        }
    }
    return out;
}

/// An Inventor face set, strip set or quad mesh, its vertices from startIndex on.
std::string nonIndexedFits(SoCallbackAction* action, const SoNonIndexedShape* shape, Listed used, bool strips)
{
    const Sources from = sourcesOf(action, shape);
    if (!from.why.empty()) return from.why;
    const long long coords = from.coords;
    const long long start = shape->startIndex.getValue();
    if (start < 0 || start > coords) return "startIndex " + std::to_string(start) + " is outside the " + std::to_string(coords) + " coordinates";
    if (used.rest) {
        const long long rest = coords - start - used.vertices;
        if (rest < 3)
            return "numVertices' last -1 takes the rest of the coordinates: " + std::to_string(std::max(0LL, rest)) + " vertices, fewer than 3";
        used.vertices += rest;
        used.faces += strips ? rest - 2 : 1;
        ++used.parts;
    }
    if (start + used.vertices > coords)
        return "uses " + std::to_string(used.vertices) + " vertices from " + std::to_string(start) + ", of " + std::to_string(coords) +
               " coordinates";
    if (std::string why = normalsFit(from.normalBinding, from.normals, nullptr, nullptr, start + used.vertices, used.faces, used.parts);
        !why.empty())
        return why;
    if (from.texture > 0 && start + used.vertices > from.texture)
        return "uses " + std::to_string(start + used.vertices) + " texture coordinates of " + std::to_string(from.texture);
    return {};
}

/// A VRML 2 IndexedFaceSet.
std::string vrmlFaceSetFits(const SoVRMLIndexedFaceSet* shape)
{
    const SoNode* coord = shape->coord.getValue();
    if (!isA(coord, SoVRMLCoordinate::getClassTypeId())) return "an IndexedFaceSet without its Coordinate node (coord)";
    const long long points = static_cast<const SoVRMLCoordinate*>(coord)->point.getNum();
    if (std::string why = indicesWithin(shape->coordIndex, points, "coordIndex", "points"); !why.empty()) return why;
    const Runs runs = runsOf(shape->coordIndex);
    if (const SoNode* normal = shape->normal.getValue()) {
        if (!isA(normal, SoVRMLNormal::getClassTypeId())) return "normal is not a Normal node";
        const long long vectors = static_cast<const SoVRMLNormal*>(normal)->vector.getNum();
        if (hasIndices(shape->normalIndex)) {
            if (std::string why = indicesWithin(shape->normalIndex, vectors, "normalIndex", "normals"); !why.empty()) return why;
        } else if (shape->normalPerVertex.getValue()) {
            if (std::string why = indicesWithin(shape->coordIndex, vectors, "coordIndex (the normals' indices too)", "normals"); !why.empty())
                return why;
        } else if (runs.runs > vectors) {
            return std::to_string(runs.runs) + " faces, " + std::to_string(vectors) + " normals";
        }
    }
    if (const SoNode* texCoord = shape->texCoord.getValue()) {
        if (!isA(texCoord, SoVRMLTextureCoordinate::getClassTypeId())) return "texCoord is not a TextureCoordinate node";
        const long long points2 = static_cast<const SoVRMLTextureCoordinate*>(texCoord)->point.getNum();
        const SoMFInt32& index = hasIndices(shape->texCoordIndex) ? shape->texCoordIndex : shape->coordIndex;
        if (std::string why = indicesWithin(index, points2, "texCoordIndex", "texture coordinates"); !why.empty()) return why;
    }
    return {};
}

/// A VRML 2 ElevationGrid: its heights, normals and texture coordinates for its grid.
std::string elevationGridFits(const SoVRMLElevationGrid* grid)
{
    const long long x = grid->xDimension.getValue(), z = grid->zDimension.getValue();
    if (x < 0 || z < 0 || x * z > limits::kMaxMeshVertices)
        return "a grid of " + std::to_string(x) + " x " + std::to_string(z) + " (at most " + std::to_string(limits::kMaxMeshVertices) + " points)";
    if (grid->height.getNum() < x * z)
        return std::to_string(grid->height.getNum()) + " heights for a grid of " + std::to_string(x) + " x " + std::to_string(z);
    if (const SoNode* normal = grid->normal.getValue()) {
        if (!isA(normal, SoVRMLNormal::getClassTypeId())) return "normal is not a Normal node";
        const long long need = grid->normalPerVertex.getValue() ? x * z : std::max(0LL, x - 1) * std::max(0LL, z - 1);
        if (static_cast<const SoVRMLNormal*>(normal)->vector.getNum() < need) return "fewer normals than the grid needs";
    }
    if (const SoNode* texCoord = grid->texCoord.getValue()) {
        if (!isA(texCoord, SoVRMLTextureCoordinate::getClassTypeId())) return "texCoord is not a TextureCoordinate node";
        if (static_cast<const SoVRMLTextureCoordinate*>(texCoord)->point.getNum() < x * z) return "fewer texture coordinates than the grid's points";
    }
    return {};
}

}  // namespace

ShapeCheck checkShape(SoCallbackAction* action, const SoNode* node)
{
    ShapeCheck out;
    auto refuse = [&](std::string why) {
        out.response = ShapeCheck::Refuse;
        out.why = std::string(node->getTypeId().getName().getString()) + ": " + why;
        return out;
    };
    // lines, points and markers give no triangles: not traversed
    for (SoType type : {SoLineSet::getClassTypeId(), SoIndexedLineSet::getClassTypeId(), SoPointSet::getClassTypeId(),
                        SoIndexedPointSet::getClassTypeId(), SoMarkerSet::getClassTypeId(), SoIndexedMarkerSet::getClassTypeId(),
                        SoVRMLIndexedLineSet::getClassTypeId(), SoVRMLPointSet::getClassTypeId()})
        if (node->isOfType(type)) {
            out.response = ShapeCheck::Skip;
            return out;
        }
    for (SoType type : {SoNurbsSurface::getClassTypeId(), SoIndexedNurbsSurface::getClassTypeId(), SoNurbsCurve::getClassTypeId(),
                        SoIndexedNurbsCurve::getClassTypeId()})
        if (node->isOfType(type)) return refuse("NURBS are not read here; export the model as triangles");
    std::string why;
    if (node->isOfType(SoIndexedFaceSet::getClassTypeId())) {
        why = indexedFits(action, static_cast<const SoIndexedShape*>(node), false);
    } else if (node->isOfType(SoIndexedTriangleStripSet::getClassTypeId())) {
        why = indexedFits(action, static_cast<const SoIndexedShape*>(node), true);
    } else if (node->isOfType(SoFaceSet::getClassTypeId())) {
        const Listed used = listedVertices(static_cast<const SoFaceSet*>(node)->numVertices, false, why);
        if (why.empty()) why = nonIndexedFits(action, static_cast<const SoNonIndexedShape*>(node), used, false);
    } else if (node->isOfType(SoTriangleStripSet::getClassTypeId())) {
        const auto* strips = static_cast<const SoTriangleStripSet*>(node);
        const Listed used = listedVertices(strips->numVertices, true, why);
        if (why.empty()) why = nonIndexedFits(action, strips, used, true);
    } else if (node->isOfType(SoQuadMesh::getClassTypeId())) {
        const auto* mesh = static_cast<const SoQuadMesh*>(node);
        const long long columns = mesh->verticesPerColumn.getValue(), rows = mesh->verticesPerRow.getValue();
        if (columns < 0 || rows < 0 || columns * rows > limits::kMaxMeshVertices)
            why = "a mesh of " + std::to_string(rows) + " x " + std::to_string(columns) + " vertices";
        else
            why = nonIndexedFits(action, mesh, {rows * columns, std::max(0LL, rows - 1) * std::max(0LL, columns - 1), std::max(0LL, columns - 1), false},
                                 false);
    } else if (node->isOfType(SoVRMLIndexedFaceSet::getClassTypeId())) {
        why = vrmlFaceSetFits(static_cast<const SoVRMLIndexedFaceSet*>(node));
    } else if (node->isOfType(SoVRMLElevationGrid::getClassTypeId())) {
        why = elevationGridFits(static_cast<const SoVRMLElevationGrid*>(node));
    }
    if (!why.empty()) return refuse(why);
    return out;
}

}  // namespace sinergia::geometry
