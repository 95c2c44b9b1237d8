#include "core/common/json_file.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace sinergia {
namespace {

/// Thrown from the parser callback when the document nests too deep.
struct TooDeep {};

int lineOfByte(const std::string& text, size_t byte)
{
    byte = std::min(byte, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

std::string typeName(const nlohmann::json& node) { return node.type_name(); }

}  // namespace

void putSpread(nlohmann::json& object, const std::string& key, const Spread& spread, double scale)
{
    object["median_" + key] = spread.median * scale;
    object["mean_" + key] = spread.mean * scale;
}

nlohmann::json parseJsonText(const std::string& text, const std::string& path)
{
    try {
        return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
            if (depth > limits::kMaxNestingDepth) throw TooDeep{};
            return true;
        });
    } catch (const TooDeep&) {
        throw InputError(path, 0, "", "nested deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels");
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based
        throw InputError(path, lineOfByte(text, e.byte > 0 ? e.byte - 1 : 0), "", std::string("not valid JSON: ") + e.what());
    } catch (const nlohmann::json::exception& e) {
        // out_of_range.406: a number that overflows a double
        throw InputError(path, 0, "", std::string("not valid JSON: ") + e.what());
    }
}

nlohmann::json readJsonFile(const std::string& path, std::uintmax_t maxBytes)
{
    return parseJsonText(readTextFile(path, maxBytes), path);
}

void JsonFields::fail(const std::string& field, const std::string& message) const
{
    throw InputError(m_file, 0, field, message);
}

const nlohmann::json& JsonFields::require(const nlohmann::json& object, const std::string& key, const std::string& path) const
{
    const std::string field = path.empty() ? key : path + "." + key;
    if (!object.is_object()) fail(path, "expected an object with the field '" + key + "', got " + typeName(object));
    const auto it = object.find(key);
    if (it == object.end()) fail(field, "missing field");
    return *it;
}

double JsonFields::number(const nlohmann::json& node, const std::string& field) const
{
    if (!node.is_number()) fail(field, "expected a number, got " + typeName(node));
    const double value = node.get<double>();
    if (!std::isfinite(value)) fail(field, "is not a finite number");
    return value;
}

long long JsonFields::integer(const nlohmann::json& node, const std::string& field, long long minimum, long long maximum) const
{
    const double value = number(node, field);
    if (value != std::floor(value)) fail(field, "expected a whole number, got " + node.dump());
    if (value < double(minimum) || value > double(maximum))
        fail(field, node.dump() + " is outside [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
    return node.is_number_float() ? static_cast<long long>(value)
           : node.is_number_unsigned() ? static_cast<long long>(node.get<unsigned long long>())
                                       : node.get<long long>();
}

std::string JsonFields::text(const nlohmann::json& node, const std::string& field) const
{
    if (!node.is_string()) fail(field, "expected text, got " + typeName(node));
    const std::string value = node.get<std::string>();
    requireUtf8(value, m_file, 0, field);
    return value;
}

bool JsonFields::boolean(const nlohmann::json& node, const std::string& field) const
{
    if (!node.is_boolean()) fail(field, "expected true or false, got " + typeName(node));
    return node.get<bool>();
}

const nlohmann::json& JsonFields::array(const nlohmann::json& node, const std::string& field, size_t maxSize) const
{
    if (!node.is_array()) fail(field, "expected a list, got " + typeName(node));
    if (node.size() > maxSize)
        fail(field, "has " + std::to_string(node.size()) + " entries, more than the limit of " + std::to_string(maxSize));
    return node;
}

Eigen::VectorXd JsonFields::vector(const nlohmann::json& node, const std::string& field, size_t size) const
{
    if (!node.is_array() || node.size() != size)
        fail(field, "expected a list of " + std::to_string(size) + " numbers" +
                        (node.is_array() ? ", got " + std::to_string(node.size()) : ", got " + typeName(node)));
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (size_t i = 0; i < size; ++i) v[static_cast<Eigen::Index>(i)] = number(node[i], field + "[" + std::to_string(i) + "]");
    return v;
}

std::vector<std::string> JsonFields::names(const nlohmann::json& node, const std::string& field, size_t maxSize,
                                           bool unique) const
{
    array(node, field, maxSize);
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (size_t i = 0; i < node.size(); ++i) {
        const std::string at = field + "[" + std::to_string(i) + "]";
        std::string name = text(node[i], at);
        if (name.empty()) fail(at, "is empty");
        if (unique && !seen.insert(name).second) fail(at, "'" + name + "' is given twice");
        names.push_back(std::move(name));
    }
    return names;
}

std::string dumpJson(const nlohmann::json& json, int indent)
{
    return json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace sinergia
