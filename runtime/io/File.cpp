#include "runtime/io/File.h"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <sys/file.h>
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

namespace {

constexpr std::string_view kTemporaryMarker = ".kage-tmp-";

/**
 * The process id in a temporary file's name `.NAME.kage-tmp-PID-XXXXXX`, or 0 when the name is
 * not one (including the older `.NAME.kage-tmp-XXXXXX`, which records no writer).
 */
pid_t temporaryFileWriter(const std::string& name) {
    if (name.empty() || name.front() != '.') return 0;
    std::size_t marker = name.rfind(kTemporaryMarker);
    if (marker == std::string::npos) return 0;
    std::string_view rest = std::string_view(name).substr(marker + kTemporaryMarker.size());
    std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string_view::npos || dash > 10 || rest.size() != dash + 7)
        return 0;
    long long pid = 0;
    for (char c : rest.substr(0, dash)) {
        if (c < '0' || c > '9') return 0;
        pid = pid * 10 + (c - '0');
    }
    if (pid <= 0 || pid > std::numeric_limits<pid_t>::max()) return 0;
    return pid_t(pid);
}

} // namespace

std::optional<std::string> resolveLinks(const std::string& path, std::string* error) {
    namespace fs = std::filesystem;
    fs::path current(path);
    // Linux gives up after 40 links too (ELOOP).
    for (int hops = 0; hops <= 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(current, ec))) return current.string();
        fs::path target = fs::read_symlink(current, ec);
        if (ec) {
            setError(error, "cannot read the symbolic link: " + ec.message());
            return std::nullopt;
        }
        current = target.is_absolute() ? target : current.parent_path() / target;
    }
    setError(error, "too many levels of symbolic links");
    return std::nullopt;
}

bool writeFileAtomically(const std::string& path, std::string_view content, std::string* error) {
    namespace fs = std::filesystem;
    std::optional<std::string> resolved = resolveLinks(path, error);
    if (!resolved) return false;
    fs::path target(*resolved);
    fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // The writer's id in the name tells removeStaleTemporaryFiles whether it is still alive; long
    // names are shortened so the temporary name stays within NAME_MAX.
    std::string stem = target.filename().string().substr(0, 200);
    std::string temporary = (directory / ("." + stem + std::string(kTemporaryMarker) +
                                          std::to_string(::getpid()) + "-XXXXXX"))
                                .string();
    int fd = ::mkstemp(temporary.data());
    if (fd < 0) {
        setError(error, std::string("cannot create a temporary file: ") + std::strerror(errno));
        return false;
    }
    // Held until close: a cleaner that finds the lock taken leaves the file alone even when the
    // id in the name is not one it can see (another pid namespace, another host).
    ::flock(fd, LOCK_EX | LOCK_NB);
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
    if (::stat(target.c_str(), &existing) == 0)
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
    if (::rename(temporary.c_str(), target.c_str()) != 0) {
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

std::size_t removeStaleTemporaryFiles(const std::string& folder,
                                      std::vector<std::string>* removed) {
    namespace fs = std::filesystem;
    std::size_t count = 0;
    std::error_code ec;
    for (auto it = fs::directory_iterator(folder.empty() ? "." : folder, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
        std::string name = it->path().filename().string();
        pid_t writer = temporaryFileWriter(name);
        if (writer == 0) continue;
        std::error_code statusError;
        if (!fs::is_regular_file(it->symlink_status(statusError))) continue;
        // Alive (0) or alive under another user (EPERM): keep. Only "no such process" is gone.
        if (::kill(writer, 0) == 0 || errno != ESRCH) continue;
        std::string path = it->path().string();
        int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) continue;
        bool unlocked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
        if (unlocked && ::unlink(path.c_str()) == 0) {
            ++count;
            if (removed) removed->push_back(path);
        }
        ::close(fd);
    }
    return count;
}

} // namespace kage::io
