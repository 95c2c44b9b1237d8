#include "app/cli/cli_args.h"
#include <algorithm>

#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sinergia::cli {

CliArgs::CliArgs(const std::vector<std::string>& args, const Spec& spec)
{
    for (const auto& arg : args)
        if (arg == "--help" || arg == "-h") {
            std::string text = "usage: " + spec.usage + "\n";
            std::string missing;
            for (const auto* names : {&spec.options, &spec.repeatable, &spec.flags})
                for (const auto& name : *names)
                    if (spec.usage.find("--" + name) == std::string::npos) missing += " --" + name;
            if (!missing.empty()) text += "undocumented options:" + missing + "\n";
            throw HelpRequested(text);
        }
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        // arguments end up in JSON files and answers, which hold UTF-8 text only
        if (arg.rfind("--", 0) != 0 || arg == "--") {
            if (!isValidUtf8(arg)) throw InputError("", 0, "argument " + std::to_string(i + 1), "is not valid UTF-8 text");
            m_positionals.push_back(arg);
            continue;
        }
        if (!isValidUtf8(arg)) throw InputError("", 0, "argument " + std::to_string(i + 1), "is not valid UTF-8 text");
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (spec.flags.count(name)) {
            if (inlineValue) throw InputError("", 0, "--" + name, "takes no value");
            m_flags.insert(name);
        } else if (spec.options.count(name) || spec.repeatable.count(name)) {
            std::string value;
            if (inlineValue) value = *inlineValue;
            else if (i + 1 < args.size()) value = args[++i];
            else throw InputError("", 0, "--" + name, "needs a value");
            if (!isValidUtf8(value)) throw InputError("", 0, "--" + name, "is not valid UTF-8 text");
            auto& values = m_options[name];
            if (!values.empty() && !spec.repeatable.count(name))
                throw InputError("", 0, "--" + name, "given twice");
            values.push_back(value);
        } else {
            throw InputError("", 0, "--" + name, "unknown option; usage: " + spec.usage);
        }
    }
    const int n = static_cast<int>(m_positionals.size());
    if (n < spec.minPositionals || n > spec.maxPositionals)
        throw InputError("", 0, "", "wrong number of arguments; usage: " + spec.usage);
}

std::optional<std::string> CliArgs::option(const std::string& name) const
{
    auto it = m_options.find(name);
    if (it == m_options.end()) return std::nullopt;
    return it->second.front();
}

std::string CliArgs::required(const std::string& name) const
{
    auto value = option(name);
    if (!value) throw InputError("", 0, "--" + name, "is required");
    return *value;
}

std::vector<std::string> CliArgs::list(const std::string& name, bool distinct) const
{
    std::vector<std::string> items;
    const auto value = option(name);
    if (!value) return items;
    const std::string field = "--" + name;
    if (value->find_first_not_of(" \t") == std::string::npos) throw InputError("", 0, field, "is an empty list");
    size_t begin = 0;
    for (;;) {
        const size_t end = value->find(',', begin);
        std::string item = value->substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
        item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
        if (item.empty()) throw InputError("", 0, field, "'" + *value + "' has an empty item (a comma too many)");
        if (distinct && std::find(items.begin(), items.end(), item) != items.end())
            throw InputError("", 0, field, "'" + item + "' is given twice");
        items.push_back(std::move(item));
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    return items;
}

std::vector<double> CliArgs::numbers(const std::string& name) const
{
    std::vector<double> values;
    for (const std::string& item : list(name, false)) {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(item.c_str(), &end);
        if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) throw InputError("", 0, "--" + name, "'" + item + "' is not a number");
        values.push_back(v);
    }
    return values;
}

std::vector<std::string> CliArgs::all(const std::string& name) const
{
    auto it = m_options.find(name);
    return it == m_options.end() ? std::vector<std::string>{} : it->second;
}

double CliArgs::number(const std::string& name, double fallback, double minimum, double maximum) const
{
    auto text = option(name);
    if (!text) return fallback;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text->c_str(), &end);
    if (text->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        throw InputError("", 0, "--" + name, "expected a number, got '" + *text + "'");
    if (value < minimum || value > maximum)
        throw InputError("", 0, "--" + name, *text + " is outside [" + std::to_string(minimum) + ", " +
                                                 std::to_string(maximum) + "]");
    return value;
}

long long CliArgs::integer(const std::string& name, long long fallback, long long minimum, long long maximum) const
{
    auto text = option(name);
    if (!text) return fallback;
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text->c_str(), &end, 10);
    if (text->empty() || *end != '\0' || errno == ERANGE)
        throw InputError("", 0, "--" + name, "expected an integer, got '" + *text + "'");
    if (value < minimum || value > maximum)
        throw InputError("", 0, "--" + name, *text + " is outside [" + std::to_string(minimum) + ", " +
                                                 std::to_string(maximum) + "]");
    return value;
}

}  // namespace sinergia::cli
