#include "core/geometry/inventor_loader.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/geometry/inventor_shapes.h"

#include <Inventor/SbMatrix.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>

namespace sinergia::geometry {
namespace {

std::mutex& coinMutex()
{
    static std::mutex mutex;
    return mutex;
}

/// Refuses, before Coin parses it, what would make the read unbounded: nesting deeper than
/// the limit (Coin's reader recurses per node) and anything that reads other files or URLs.
void screen(const std::string& path, const std::string& text)
{
    int depth = 0, line = 1;
    bool inString = false, inComment = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            inComment = false;
            continue;
        }
        if (inComment) continue;
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '#') inComment = true;
        else if (c == '"') inString = true;
        else if (c == '{' || c == '[') {
            if (++depth > limits::kMaxXmlDepth)
                throw InputError(path, line, "", "nesting deeper than " + std::to_string(limits::kMaxXmlDepth) + " levels (the limit)");
        } else if (c == '}' || c == ']') {
            depth = std::max(0, depth - 1);
        } else if (std::isalpha(static_cast<unsigned char>(c)) && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])))) {
            size_t end = i;
            while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
            const std::string word = text.substr(i, end - i);
            // File and Inline nodes, texture and sound files, URLs of anchors and scripts
            if (word == "File" || word == "Inline" || word == "WWWInline" || word == "filename" || word == "url")
                throw InputError(path, line, word, "reading other files from a model is not supported; inline the geometry");
            i = end - 1;
        }
    }
}

struct Collector {
    TriangleMesh* mesh;
    Eigen::Vector3d scale;
    std::string path;
    std::string error;
};

void addTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* a, const SoPrimitiveVertex* b,
                 const SoPrimitiveVertex* c)
{
    auto& out = *static_cast<Collector*>(data);
    if (!out.error.empty()) return;
    if (out.mesh->vertices.size() + 3 > size_t(limits::kMaxMeshVertices)) {
        out.error = "more than " + std::to_string(limits::kMaxMeshVertices) + " vertices (the limit)";
        return;
    }
    const SbMatrix& model = action->getModelMatrix();
    const int base = static_cast<int>(out.mesh->vertices.size());
    for (const SoPrimitiveVertex* v : {a, b, c}) {
        SbVec3f p;
        model.multVecMatrix(v->getPoint(), p);
        const Eigen::Vector3d vertex = Eigen::Vector3d(p[0], p[1], p[2]).cwiseProduct(out.scale);
        if (!finiteWithin(vertex.x(), limits::kMaxCoordinate) || !finiteWithin(vertex.y(), limits::kMaxCoordinate) ||
            !finiteWithin(vertex.z(), limits::kMaxCoordinate)) {
            out.error = "a vertex is not finite or farther than 1e6 m";
            return;
        }
        out.mesh->vertices.push_back(vertex);
    }
    out.mesh->triangles.emplace_back(base, base + 1, base + 2);
}

/// Before Coin generates a shape's triangles: skip what has none, stop at what it would read
/// past the end of (checkShape).
SoCallbackAction::Response screenShape(void* data, SoCallbackAction* action, const SoNode* node)
{
    auto& out = *static_cast<Collector*>(data);
    const ShapeCheck check = checkShape(action, node);
    if (check.response == ShapeCheck::Skip) return SoCallbackAction::PRUNE;
    if (check.response == ShapeCheck::Refuse) {
        if (out.error.empty()) out.error = check.why;
        return SoCallbackAction::ABORT;
    }
    return SoCallbackAction::CONTINUE;
}

/// Coin's read errors, first one kept ("... Occurred at line N in FILE").
void keepReadError(const SoError* error, void* data)
{
    auto& message = *static_cast<std::string*>(data);
    if (message.empty()) message = error->getDebugString().getString();
}

}  // namespace

bool isInventorFile(const std::string& path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".iv" || extension == ".wrl" || extension == ".vrml";
}

std::shared_ptr<const TriangleMesh> loadInventorMesh(const std::string& path, const Eigen::Vector3d& scale)
{
    checkInputFile(path, limits::kMaxMeshBytes);
    if (!scale.allFinite() || (scale.array().abs() < 1e-9).any())
        throw InputError(path, 0, "scale", "mesh scale factors must be finite and non-zero");
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw InputError(path, 0, "", "cannot read the file");
    screen(path, text);

    auto mesh = std::make_shared<TriangleMesh>();
    std::string readError;
    Collector collector{mesh.get(), scale, path, {}};
    {
        std::lock_guard<std::mutex> lock(coinMutex());
        static std::once_flag initialised;
        std::call_once(initialised, [] { SoDB::init(); });
        SoReadError::setHandlerCallback(keepReadError, &readError);
        SoInput input;
        input.setBuffer(text.data(), text.size());
        SoSeparator* root = SoDB::readAll(&input);
        SoReadError::setHandlerCallback(nullptr, nullptr);
        if (root) {
            root->ref();
            SoCallbackAction action;
            action.addPreCallback(SoShape::getClassTypeId(), screenShape, &collector);
            action.addTriangleCallback(SoShape::getClassTypeId(), addTriangle, &collector);
            action.apply(root);
            root->unref();
        }
        if (!root) {
            // "Coin read error: <what>\n\tOccurred at line N in <buffer>"
            std::smatch m;
            int line = 0;
            if (std::regex_search(readError, m, std::regex("line\\s+(\\d+)"))) line = std::stoi(m[1]);
            std::string what = readError.substr(0, readError.find('\n'));
            const std::string prefix = "Coin read error: ";
            if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
            throw InputError(path, line, "", "cannot read as Open Inventor or VRML: " + (what.empty() ? "not such a file" : what));
        }
    }
    if (!collector.error.empty()) throw InputError(path, 0, "", collector.error);
    if (mesh->triangles.empty()) throw InputError(path, 0, "", "mesh holds no triangles");
    return mesh;
}

}  // namespace sinergia::geometry
