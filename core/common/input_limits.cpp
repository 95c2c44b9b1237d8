#include "core/common/input_limits.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <sys/stat.h>

namespace sinergia {

void checkInputFile(const std::string& path, std::uintmax_t maxBytes)
{
    // C's calls would read the name up to its first NUL: another file
    if (path.find('\0') != std::string::npos) throw InputError(path.substr(0, path.find('\0')), 0, "", "the file name holds a NUL byte");
    struct stat info {};
    // stat follows links: a link to a device is a device
    if (::stat(path.c_str(), &info) != 0) throw InputError(path, 0, "", "no such file");
    if (S_ISDIR(info.st_mode)) throw InputError(path, 0, "", "is a folder, not a file");
    if (!S_ISREG(info.st_mode))
        throw InputError(path, 0, "", "is not a regular file (a device, FIFO or socket): refused before reading");
    if (static_cast<std::uintmax_t>(info.st_size) > maxBytes)
        throw InputError(path, 0, "", "is " + std::to_string(info.st_size) + " bytes, more than the limit of " +
                                          std::to_string(maxBytes) + " bytes for this kind of file");
}

long long motionSteps(double largest, double resolution)
{
    if (!(largest > 0.0)) return 1;
    const double steps = std::ceil(largest / resolution - 1e-9);
    if (!(steps <= double(limits::kMaxMotionSteps))) return limits::kMaxMotionSteps + 1;
    return std::max(1LL, static_cast<long long>(steps));
}

bool isValidUtf8(const std::string& text)
{
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const size_t n = text.size();
    for (size_t i = 0; i < n;) {
        const unsigned char c = s[i];
        int extra = 0;
        unsigned int code = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            extra = 1;
            code = c & 0x1Fu;
        } else if ((c & 0xF0) == 0xE0) {
            extra = 2;
            code = c & 0x0Fu;
        } else if ((c & 0xF8) == 0xF0) {
            extra = 3;
            code = c & 0x07u;
        } else {
            return false;
        }
        if (i + size_t(extra) >= n) return false;
        for (int k = 1; k <= extra; ++k) {
            const unsigned char next = s[i + size_t(k)];
            if ((next & 0xC0) != 0x80) return false;
            code = (code << 6) | (next & 0x3Fu);
        }
        // overlong forms, surrogates and code points past U+10FFFF
        if ((extra == 1 && code < 0x80) || (extra == 2 && code < 0x800) || (extra == 3 && code < 0x10000) ||
            (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF)
            return false;
        i += size_t(extra) + 1;
    }
    return true;
}

void requireUtf8(const std::string& text, const std::string& file, int line, const std::string& field)
{
    if (!isValidUtf8(text)) throw InputError(file, line, field, "is not valid UTF-8 text");
}

int xmlNestingDepth(const std::string& text)
{
    int depth = 0, deepest = 0;
    const size_t n = text.size();
    for (size_t i = 0; i < n; ++i) {
        if (text[i] != '<') continue;
        if (text.compare(i, 4, "<!--") == 0) {
            const size_t end = text.find("-->", i + 4);
            if (end == std::string::npos) break;
            i = end + 2;
        } else if (text.compare(i, 9, "<![CDATA[") == 0) {
            const size_t end = text.find("]]>", i + 9);
            if (end == std::string::npos) break;
            i = end + 2;
        } else if (i + 1 < n && (text[i + 1] == '?' || text[i + 1] == '!')) {
            const size_t end = text.find('>', i + 2);
            if (end == std::string::npos) break;
            i = end;
        } else if (i + 1 < n && text[i + 1] == '/') {
            depth = std::max(0, depth - 1);
            const size_t end = text.find('>', i + 2);
            if (end == std::string::npos) break;
            i = end;
        } else {
            // an opening tag: find its end outside quotes
            char quote = 0;
            size_t j = i + 1;
            for (; j < n; ++j) {
                if (quote) {
                    if (text[j] == quote) quote = 0;
                } else if (text[j] == '"' || text[j] == '\'') {
                    quote = text[j];
                } else if (text[j] == '>') {
                    break;
                }
            }
            if (j >= n) break;
            if (text[j - 1] != '/') deepest = std::max(deepest, ++depth);
            i = j;
        }
    }
    return deepest;
}

std::string readXmlText(const std::string& path, std::uintmax_t maxBytes)
{
    std::string text = readTextFile(path, maxBytes);
    if (const int depth = xmlNestingDepth(text); depth > limits::kMaxXmlDepth)
        throw InputError(path, 0, "", "elements nested " + std::to_string(depth) + " deep, more than the limit of " +
                                          std::to_string(limits::kMaxXmlDepth));
    if (!isValidUtf8(text)) throw InputError(path, 0, "", "is not valid UTF-8 text");
    return text;
}

}  // namespace sinergia
