#include "scene/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "scene/scene.h"

namespace tarmac {

void writeFileAtomically(const std::string& path, const std::function<bool(FILE*, std::string&)>& write) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    int fd = mkstemp(tmp.data());
    if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
    std::string err;
    FILE* f = fdopen(fd, "wb");
    bool ok = f && write(f, err);
    if (ok && (std::fflush(f) != 0 || std::ferror(f))) ok = false, err = std::strerror(errno);
    if (f ? std::fclose(f) != 0 : ::close(fd) != 0) ok = false;
    if (ok) {
        ::chmod(tmp.c_str(), 0644); // mkstemp makes it private; outputs are ordinary files
        std::error_code ec;
        fs::rename(tmp, target, ec);
        if (!ec) return;
        err = ec.message();
    }
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write: " + (err.empty() ? "write failed" : err));
}

} // namespace tarmac
