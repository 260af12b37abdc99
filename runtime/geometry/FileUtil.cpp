#include "runtime/geometry/FileUtil.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace kage::geometry {

std::string readFileCapped(const std::string& path, std::string& out, std::size_t maxBytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return "is a directory, not a mesh file";
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return std::string("cannot open: ") + std::strerror(errno);
    out.clear();
    char buffer[1 << 16];
    std::size_t n;
    // Read in chunks rather than trusting the size on disk: pipes and /proc files report 0.
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
        if (out.size() + n > maxBytes) {
            std::fclose(file);
            out.clear();
            return "file is larger than the " + std::to_string(maxBytes >> 20) +
                   " MiB limit for meshes";
        }
        out.append(buffer, n);
    }
    bool failed = std::ferror(file);
    std::fclose(file);
    if (failed) return "read error";
    return {};
}

std::string writeFileAtomically(const std::string& path, const std::string& contents) {
    std::string temporary = path + ".tmp" + std::to_string(::getpid());
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) return std::string("cannot write: ") + std::strerror(errno);
    bool ok = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
    ok = std::fflush(file) == 0 && ok;
    ok = std::fclose(file) == 0 && ok;
    if (!ok) {
        std::remove(temporary.c_str());
        return "cannot write (disk full?)";
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::remove(temporary.c_str());
        return "cannot replace the file: " + ec.message();
    }
    return {};
}

} // namespace kage::geometry
