// core/common: stop tokens, atomic file writes, the CSV reader.

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/stop_token.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sinergia {
namespace {

namespace fs = std::filesystem;

// A default token never stops; a source's tokens (and their copies) see its request; a time
// limit adds a deadline, and the earlier deadline wins.
TEST(StopToken, SourcesCancelAndLimitsExpire)
{
    EXPECT_FALSE(StopToken().stopRequested());
    StopSource source;
    const StopToken token = source.token();
    const StopToken copy = token;
    const StopToken limited = token.withTimeLimit(1e6);
    EXPECT_FALSE(token.stopRequested());
    EXPECT_EQ(limited.reason(), StopReason::None);
    source.requestStop();
    EXPECT_TRUE(source.stopRequested());
    EXPECT_EQ(copy.reason(), StopReason::Cancelled);
    EXPECT_EQ(limited.reason(), StopReason::Cancelled);

    const StopToken expired = StopToken().withTimeLimit(0.0);
    EXPECT_EQ(expired.reason(), StopReason::Deadline);
    EXPECT_EQ(expired.withTimeLimit(1e6).reason(), StopReason::Deadline) << "the earlier deadline stays";
    EXPECT_FALSE(StopToken().withTimeLimit(1e12).stopRequested()) << "a century or more adds no deadline";
}

// A write replaces the file whole and leaves nothing else in the folder; a folder that does
// not exist is an error naming the path.
TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporaries)
{
    test::TempDir dir;
    const std::string file = dir.path("out.txt");
    writeFileAtomically(file, "first\n");
    writeFileAtomically(file, "second, longer\n");
    EXPECT_EQ(readTextFile(file), "second, longer\n");
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir.path(""))) entries += entry.is_regular_file();
    EXPECT_EQ(entries, 1);
    try {
        writeFileAtomically(dir.path("missing/out.txt"), "x");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
    }
    EXPECT_THROW(readTextFile(dir.path("none.txt")), InputError);
}

// Comments and blank lines are skipped, cells trimmed, rows keep their file lines; a ragged row
// and a cell that is not a number name their line (and column).
TEST(Csv, LinesCellsAndErrors)
{
    test::TempDir dir;
    const std::string file = dir.path("t.csv");
    std::ofstream(file) << "# a comment\n a , b \n\n1, 2\n# between\n3,4.5\n";
    const CsvFile csv = readCsv(file);
    EXPECT_EQ(csv.header, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(csv.headerLine, 2);
    ASSERT_EQ(csv.rows.size(), 2u);
    EXPECT_EQ(csv.lines, (std::vector<int>{4, 6}));
    EXPECT_DOUBLE_EQ(csv.number(1, csv.column("b")), 4.5);
    EXPECT_EQ(csv.column("c"), -1);
    std::ofstream(file) << "a,b\n1,2\n3\n";
    try {
        readCsv(file);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
    }
    std::ofstream(file) << "a,b\n1,x\n";
    const CsvFile bad = readCsv(file);
    try {
        bad.number(0, 1);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "b");
    }
    EXPECT_EQ(splitCsvLine("x, y ,z"), (std::vector<std::string>{"x", "y", "z"}));
    // a column named twice: which one a reader takes would be a guess
    std::ofstream(file) << "# c\nx,y,z,x\n1,2,3,4\n";
    try {
        readCsv(file);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "x");
        EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace sinergia
