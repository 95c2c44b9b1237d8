#include "core/common/atomic_file.h"

#include "core/common/error.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sinergia {
namespace {

namespace fs = std::filesystem;

/// Removes the temporary file unless the write was committed (renamed).
class TemporaryFile {
public:
    explicit TemporaryFile(std::string path) : m_path(std::move(path)) {}
    ~TemporaryFile()
    {
        if (m_fd >= 0) ::close(m_fd);
        if (!m_committed) ::unlink(m_path.c_str());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    const std::string& path() const { return m_path; }
    int& fd() { return m_fd; }
    void commit() { m_committed = true; }

private:
    std::string m_path;
    int m_fd = -1;
    bool m_committed = false;
};

bool processRuns(long pid)
{
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

int removeStaleTemporaries(const std::string& path)
{
    const fs::path target(path);
    const std::string prefix = target.filename().string() + ".tmp-";
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code error;
    fs::directory_iterator it(folder, error);
    if (error) return 0;
    int removed = 0;
    for (const fs::directory_iterator end; it != end; it.increment(error)) {
        if (error) break;
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
        const long pid = std::stol(digits);
        if (pid == long(::getpid()) || processRuns(pid)) continue;
        std::error_code ignored;
        if (fs::remove(it->path(), ignored)) ++removed;
    }
    return removed;
}

namespace {

void writeAll(int fd, const std::string& path, const std::string& contents)
{
    const char* data = contents.data();
    size_t left = contents.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) throw InputError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
        data += written;
        left -= size_t(written);
    }
}

/// The descriptor a name of the process's own streams means (/dev/stdout, /dev/fd/N,
/// /proc/self/fd/N), or -1: written to directly, whatever it is open on (a file opened for
/// appending stays appended to, a pipe stays a pipe).
int ownStream(const std::string& path)
{
    if (path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::string p = prefix;
        if (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
            path.find_first_not_of("0123456789", p.size()) == std::string::npos && path.size() - p.size() <= 6)
            return std::stoi(path.substr(p.size()));
    }
    return -1;
}

/// A device or FIFO (a pipe) is written in place, never replaced by a file; a FIFO nobody reads
/// is refused instead of waited on, and so is a socket (open(2) cannot write one).
void writeSpecialFile(const std::string& path, const std::string& contents, const struct stat& info)
{
    if (S_ISSOCK(info.st_mode)) throw InputError(path, 0, "", "is a socket: output goes to a file, a device or a FIFO");
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw InputError(path, 0, "", errno == ENXIO ? std::string("is a FIFO that no process reads")
                                                     : std::string("cannot write (") + std::strerror(errno) + ")");
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    try {
        writeAll(fd, path, contents);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) throw InputError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
}

}  // namespace

void writeFileAtomically(const std::string& given, const std::string& contents)
{
    if (given.empty()) throw InputError(given, 0, "", "no file name given");
    if (given.find('\0') != std::string::npos) throw InputError(given.substr(0, given.find('\0')), 0, "", "the file name holds a NUL byte");
    struct stat info {};
    const bool exists = ::stat(given.c_str(), &info) == 0;
    if (exists && S_ISDIR(info.st_mode)) throw InputError(given, 0, "", "is a folder: give the name of a file to write");
    if (given.back() == '/') throw InputError(given, 0, "", "names a folder: give the name of a file to write");
    if (const int fd = ownStream(given); fd >= 0) {
        if (::fcntl(fd, F_GETFD) < 0) throw InputError(given, 0, "", "names a stream this process does not have open");
        writeAll(fd, given, contents);
        return;
    }
    if (exists && !S_ISREG(info.st_mode)) {
        writeSpecialFile(given, contents, info);
        return;
    }
    // a symbolic link stays one: the file it names is replaced, beside itself
    std::string path = given;
    struct stat link {};
    if (::lstat(given.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
        if (!exists) throw InputError(given, 0, "", "is a symbolic link to a file that does not exist");
        std::error_code error;
        path = fs::canonical(given, error).string();
        if (error) throw InputError(given, 0, "", "cannot resolve the symbolic link: " + error.message());
    }
    removeStaleTemporaries(path);

    TemporaryFile temporary(path + ".tmp-" + std::to_string(::getpid()));
    temporary.fd() = ::open(temporary.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (temporary.fd() < 0)
        throw InputError(given, 0, "", std::string("cannot write (") + std::strerror(errno) + "; does the folder exist?)");
    writeAll(temporary.fd(), given, contents);
    if (::fsync(temporary.fd()) != 0 && errno != EINVAL && errno != EROFS)
        throw InputError(given, 0, "", std::string("write failed: ") + std::strerror(errno));
    const int closed = ::close(temporary.fd());
    temporary.fd() = -1;
    if (closed != 0) throw InputError(given, 0, "", std::string("write failed: ") + std::strerror(errno));
    if (::rename(temporary.path().c_str(), path.c_str()) != 0)
        throw InputError(given, 0, "", std::string("cannot replace the file: ") + std::strerror(errno));
    temporary.commit();
}

FolderLock::FolderLock(const std::string& folder, const std::string& field)
{
    const std::string path = (fs::path(folder) / ".lock").string();
    m_fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (m_fd < 0) throw InputError(folder, 0, field, std::string("cannot lock the folder (") + std::strerror(errno) + ")");
    if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
        const int why = errno;
        char holder[32] = {};
        const ssize_t n = ::pread(m_fd, holder, sizeof holder - 1, 0);
        ::close(m_fd);
        m_fd = -1;
        if (why != EWOULDBLOCK) throw InputError(folder, 0, field, std::string("cannot lock the folder (") + std::strerror(why) + ")");
        const std::string pid = n > 0 ? std::string(holder, size_t(n)) : std::string();
        throw InputError(folder, 0, field,
                         "another process" + (pid.empty() ? std::string() : " (pid " + pid + ")") +
                             " is writing this folder: wait for it to finish, or give another folder");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(m_fd, 0) == 0 && ::pwrite(m_fd, pid.data(), pid.size(), 0) < 0) {
        // the pid is only for the message of a second writer
    }
}

FolderLock::~FolderLock()
{
    if (m_fd >= 0) ::close(m_fd);  // closing drops the lock; the file stays for the next writer
}

std::string readTextFile(const std::string& path, std::uintmax_t maxBytes)
{
    checkInputFile(path, maxBytes);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "", "cannot open file");
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, size_t(in.gcount()));
        // the file may grow while it is read
        if (text.size() > maxBytes) throw InputError(path, 0, "", "grew past the size limit while being read");
    }
    if (in.bad()) throw InputError(path, 0, "", "read failed");
    return text;
}

void createOutputFolder(const std::string& path, const std::string& field)
{
    namespace fs = std::filesystem;
    if (path.find('\0') != std::string::npos) throw InputError(path.substr(0, path.find('\0')), 0, field, "the folder name holds a NUL byte");
    std::error_code error;
    if (fs::exists(path, error) && !fs::is_directory(path, error))
        throw InputError(path, 0, field, "is a file: a folder of output files is written here");
    fs::create_directories(path, error);
    if (error) throw InputError(path, 0, field, "cannot create the folder: " + error.message());
}

}  // namespace sinergia
