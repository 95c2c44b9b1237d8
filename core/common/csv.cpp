#include "core/common/csv.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace sinergia {

std::vector<std::string> splitCsvLine(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream stream(line);
    while (std::getline(stream, cell, ',')) {
        const auto first = cell.find_first_not_of(" \t\r");
        const auto last = cell.find_last_not_of(" \t\r");
        cells.push_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1));
    }
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

void requireDistinctColumns(const std::vector<std::string>& names, const std::string& path, int line, bool ignoreCase)
{
    std::map<std::string, size_t> seen;
    for (size_t c = 0; c < names.size(); ++c) {
        if (names[c].empty()) continue;
        std::string key = names[c];
        if (ignoreCase) std::transform(key.begin(), key.end(), key.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        const auto [at, fresh] = seen.emplace(key, c);
        if (!fresh)
            throw InputError(path, line, names[c],
                             "column named twice (columns " + std::to_string(at->second + 1) + " and " + std::to_string(c + 1) + ")");
    }
}

int CsvFile::column(const std::string& name) const
{
    for (size_t c = 0; c < header.size(); ++c)
        if (header[c] == name) return static_cast<int>(c);
    return -1;
}

double CsvFile::number(size_t row, int column) const
{
    const std::string& cell = rows[row][size_t(column)];
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        throw InputError(path, lines[row], header[size_t(column)],
                         "'" + (cell.size() > 40 ? cell.substr(0, 40) + "..." : cell) + "' is not a finite number");
    return value;
}

CsvFile readCsv(const std::string& path)
{
    checkInputFile(path, limits::kMaxCsvBytes);
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "", "cannot open file");
    CsvFile csv;
    long long cells = 0;
    csv.path = path;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
        // names end up in JSON files: text must be UTF-8
        requireUtf8(line, path, number, "");
        auto row = splitCsvLine(line);
        cells += static_cast<long long>(row.size());
        if (cells > limits::kMaxCsvCells)
            throw InputError(path, number, "", "more than " + std::to_string(limits::kMaxCsvCells) + " cells (the limit)");
        if (csv.header.empty()) {
            csv.header = std::move(row);
            if (csv.header.size() > size_t(limits::kMaxJoints) + 16)
                throw InputError(path, number, "", "more than " + std::to_string(limits::kMaxJoints + 16) + " columns (the limit)");
            csv.headerLine = number;
            requireDistinctColumns(csv.header, path, number);
            continue;
        }
        if (row.size() != csv.header.size())
            throw InputError(path, number, "", "has " + std::to_string(row.size()) + " values, the header has " +
                                                   std::to_string(csv.header.size()));
        csv.rows.push_back(std::move(row));
        csv.lines.push_back(number);
    }
    if (csv.header.empty()) throw InputError(path, 0, "", "empty file: expected a header line");
    return csv;
}

}  // namespace sinergia
