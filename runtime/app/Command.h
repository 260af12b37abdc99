#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace kage::app {

/** Exit codes shared by every command (ARCHITECTURE.md, "the command-line contract"). */
enum ExitCode : int { kExitOk = 0, kExitBadInput = 1, kExitUsage = 2 };

/** Thrown by argument parsing; main prints it with the command's usage and exits 2. */
struct UsageError {
    std::string message;
};

/**
 * The arguments of one command after its name, read option by option.
 * \code
 * Arguments args(argv);
 * bool json = args.flag("--report", "json");   // --report json
 * auto out = args.value("--out");               // --out DIR
 * auto files = args.positionals();              // what is left; unknown options are usage errors
 * \endcode
 */
class Arguments {
public:
    explicit Arguments(std::vector<std::string> words) : m_words(std::move(words)) {}

    bool helpRequested() const;
    /** Removes `--name` and returns whether it was there. */
    bool flag(const std::string& name);
    /** Removes `--name VALUE` (or `--name=VALUE`) and returns VALUE; usage error when VALUE is
     * missing. */
    std::optional<std::string> value(const std::string& name);
    /** Every occurrence of `--name VALUE`, in order. */
    std::vector<std::string> values(const std::string& name);
    /** What is left; any remaining word starting with `--` is a usage error. */
    std::vector<std::string> positionals();

private:
    std::vector<std::string> m_words;
};

/** One `kage` subcommand. Commands register themselves with KAGE_COMMAND in their own file. */
struct CommandInfo {
    std::string name;
    std::string summary;
    std::string usage; // full --help text
    std::function<int(Arguments&)> run;
};

std::vector<CommandInfo>& commandRegistry();

/**
 * The files a list of PATH arguments names: files as given, folders searched recursively for
 * files `accept` takes (sorted). A path that does not exist is left in, so the command reports it.
 */
std::vector<std::string> expandPaths(const std::vector<std::string>& paths,
                                     const std::function<bool(const std::string&)>& accept);

struct CommandRegistrar {
    explicit CommandRegistrar(CommandInfo info) { commandRegistry().push_back(std::move(info)); }
};

#define KAGE_COMMAND_CONCAT2(a, b) a##b
#define KAGE_COMMAND_CONCAT(a, b) KAGE_COMMAND_CONCAT2(a, b)
/** KAGE_COMMAND({"name", "summary", "usage", runFunction}); at namespace scope in a commands/ file.
 */
#define KAGE_COMMAND(...)                                                                          \
    static ::kage::app::CommandRegistrar KAGE_COMMAND_CONCAT(kageCommand_, __LINE__)(              \
        ::kage::app::CommandInfo __VA_ARGS__)

} // namespace kage::app
