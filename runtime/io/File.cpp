#include "runtime/io/File.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace kage::io {

namespace {

/** "16 MiB", "64 KiB" or "100 bytes": the cap as a designer would write it. */
std::string sizeText(std::size_t bytes) {
    constexpr std::size_t kKiB = 1024, kMiB = 1024 * 1024;
    if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
    return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

std::string tooLarge(std::size_t maxBytes) {
    return "the file is too large (the limit is " + sizeText(maxBytes) + ")";
}

void setError(std::string* error, std::string message) {
    if (error) *error = std::move(message);
}

} // namespace

std::optional<std::string> readTextFile(const std::string& path, std::size_t maxBytes,
                                        std::string* error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        setError(error, "is a directory");
        return std::nullopt;
    }
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) {
        setError(error, std::string("cannot open: ") + std::strerror(errno));
        return std::nullopt;
    }
    // A regular file that is already over the cap is refused without reading it.
    struct stat status {};
    if (::fstat(::fileno(file), &status) == 0 && S_ISREG(status.st_mode) &&
        std::uintmax_t(status.st_size) > maxBytes) {
        std::fclose(file);
        setError(error, tooLarge(maxBytes));
        return std::nullopt;
    }
    std::string content;
    char buffer[65536];
    std::size_t n;
    // Read in chunks rather than trusting the size on disk: pipes and /proc files report 0.
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
        if (content.size() + n > maxBytes) {
            std::fclose(file);
            setError(error, tooLarge(maxBytes));
            return std::nullopt;
        }
        content.append(buffer, n);
    }
    bool failed = std::ferror(file);
    std::fclose(file);
    if (failed) {
        setError(error, "read error");
        return std::nullopt;
    }
    return content;
}

std::optional<std::string> readTextFile(const std::string& path, std::size_t maxBytes,
                                        core::Diagnostics& diagnostics,
                                        const core::SourceLocation& where) {
    std::string error;
    auto content = readTextFile(path, maxBytes, &error);
    if (!content) diagnostics.error(where.file.empty() ? core::SourceLocation{path} : where, error);
    return content;
}

bool writeFileAtomically(const std::string& path, std::string_view content, std::string* error) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string temporary =
        (directory / ("." + target.filename().string() + ".kage-tmp-XXXXXX")).string();
    int fd = ::mkstemp(temporary.data());
    if (fd < 0) {
        setError(error, std::string("cannot create a temporary file: ") + std::strerror(errno));
        return false;
    }
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            setError(error, std::string("write failed: ") + std::strerror(errno));
            ::close(fd);
            ::unlink(temporary.c_str());
            return false;
        }
        data += written;
        left -= std::size_t(written);
    }
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0)
        ::fchmod(fd, existing.st_mode & 07777);
    else
        ::fchmod(fd, 0644);
    bool flushed = ::fsync(fd) == 0;
    flushed = ::close(fd) == 0 && flushed; // closed even when fsync failed
    if (!flushed) {
        setError(error, std::string("flush failed: ") + std::strerror(errno));
        ::unlink(temporary.c_str());
        return false;
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        setError(error, std::string("rename failed: ") + std::strerror(errno));
        ::unlink(temporary.c_str());
        return false;
    }
    // The rename is only durable once the folder's entry is on disk too.
    int dirFd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
    if (dirFd >= 0) {
        ::fsync(dirFd);
        ::close(dirFd);
    }
    return true;
}

} // namespace kage::io
