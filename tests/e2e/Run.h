#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace kage::test {

struct RunResult {
    int exitCode = -1;
    bool signaled = false;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/** Runs `kage ARGS` (a shell fragment) with a timeout; never lets a hang stall the suite. */
inline RunResult runKage(const std::string& args) {
    std::string dir = testing::TempDir();
    // Named per process: ctest runs several test executables at once, each running kage.
    std::string tag = std::to_string(getpid());
    std::string out = dir + "kage-run-out-" + tag + ".txt",
                err = dir + "kage-run-err-" + tag + ".txt";
    std::string command = "KAGE_ROOT=" KAGE_SOURCE_DIR " timeout -s KILL 60 " KAGE_BINARY_DIR
                          "/bin/kage " +
                          args + " >" + out + " 2>" + err + " </dev/null";
    int status = std::system(command.c_str());
    RunResult r;
    if (WIFEXITED(status)) {
        r.exitCode = WEXITSTATUS(status);
        r.signaled = r.exitCode >= 128; // the shell reports a killed child as 128+N
    } else {
        r.signaled = true;
    }
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

} // namespace kage::test
