#pragma once

#include <exception>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sinergia::cli {

/// Thrown by CliArgs for `--help` or `-h`: the command's usage, to print on standard output
/// (exit 0). The usage is the spec's own text, followed by a line naming any option the spec
/// accepts that the text does not mention (the tests require there be none).
class HelpRequested : public std::exception {
public:
    explicit HelpRequested(std::string text) : m_text(std::move(text)) {}
    const char* what() const noexcept override { return m_text.c_str(); }

private:
    std::string m_text;
};

/// Whether the first argument of a command group (`demo`, `synergies`, `arm`) asks for its usage.
inline bool asksForHelp(const std::vector<std::string>& args)
{
    return !args.empty() && (args[0] == "--help" || args[0] == "-h");
}

/// Command-line arguments of one subcommand: positionals, `--name value` options (some
/// repeatable) and `--flag`s. Anything not declared is an error naming it.
class CliArgs {
public:
    struct Spec {
        std::set<std::string> options;     ///< take one value
        std::set<std::string> repeatable;  ///< take one value, may repeat
        std::set<std::string> flags;       ///< take none
        int minPositionals = 0;
        int maxPositionals = 0;
        std::string usage;
    };

    /// @throws InputError for an unknown option, a missing value or a wrong count of positionals;
    ///         HelpRequested when the arguments ask for help.
    CliArgs(const std::vector<std::string>& args, const Spec& spec);

    const std::vector<std::string>& positionals() const { return m_positionals; }
    bool flag(const std::string& name) const { return m_flags.count(name) > 0; }
    std::optional<std::string> option(const std::string& name) const;
    /// The option's value; throws InputError naming it when absent.
    std::string required(const std::string& name) const;
    std::vector<std::string> all(const std::string& name) const;
    /// The option's comma-separated items, trimmed (empty when the option is absent).
    /// @throws InputError naming it for an empty list, an empty item (a trailing comma, ",,") or,
    ///         with `distinct`, an item given twice.
    std::vector<std::string> list(const std::string& name, bool distinct = true) const;
    /// The option's comma-separated numbers (list(name, false) as finite numbers).
    std::vector<double> numbers(const std::string& name) const;

    /// Numbers with range checks; throw InputError naming the option.
    double number(const std::string& name, double fallback, double minimum, double maximum) const;
    long long integer(const std::string& name, long long fallback, long long minimum, long long maximum) const;

private:
    std::vector<std::string> m_positionals;
    std::map<std::string, std::vector<std::string>> m_options;
    std::set<std::string> m_flags;
};

}  // namespace sinergia::cli
