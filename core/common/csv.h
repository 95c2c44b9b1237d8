#pragma once

#include <string>
#include <vector>

namespace sinergia {

/// A comma-separated file as text cells: the header and the data rows with their 1-based
/// line numbers. Blank lines and lines starting with '#' are skipped; cells are trimmed.
struct CsvFile {
    std::string path;
    std::vector<std::string> header;
    int headerLine = 0;
    std::vector<std::vector<std::string>> rows;
    std::vector<int> lines;

    /// Column index of `name`, or -1.
    int column(const std::string& name) const;
    /// Cell (row, column) as a finite number. @throws InputError naming file, line and column.
    double number(size_t row, int column) const;
};

/// @throws InputError naming the file: cannot open, no header, or a row whose cell count
///         differs from the header's (with its line).
CsvFile readCsv(const std::string& path);

std::vector<std::string> splitCsvLine(const std::string& line);

/// @throws InputError naming the file, the line and the name when two of `names` (a header's
///         columns) are the same (ignoring case with `ignoreCase`); empty names are not compared.
void requireDistinctColumns(const std::vector<std::string>& names, const std::string& path, int line, bool ignoreCase = false);

}  // namespace sinergia
