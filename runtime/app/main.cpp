#include "runtime/app/Command.h"
#include "runtime/core/Text.h"

#include <cstdio>
#include <exception>
#include <iostream>

using namespace kage::app;

static void printOverview() {
    std::cout << "usage: kage COMMAND [ARGS...]\n\nKage's command-line tool. Commands:\n";
    for (const CommandInfo& c : commandRegistry()) {
        std::cout << "  " << c.name << std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ')
                  << c.summary << "\n";
    }
    std::cout << "\n`kage COMMAND --help` describes one command.\n";
}

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    if (argc < 2) {
        printOverview();
        return kExitUsage;
    }
    std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printOverview();
        return kExitOk;
    }
    std::vector<std::string> names;
    for (const CommandInfo& c : commandRegistry()) {
        names.push_back(c.name);
        if (c.name != name) continue;
        Arguments args(std::vector<std::string>(argv + 2, argv + argc));
        if (args.helpRequested()) {
            std::cout << c.usage;
            return kExitOk;
        }
        try {
            return c.run(args);
        } catch (const UsageError& e) {
            std::cerr << "kage " << c.name << ": " << e.message << "\n\n" << c.usage;
            return kExitUsage;
        } catch (const std::exception& e) {
            std::cerr << "kage " << c.name << ": error: " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    std::cerr << "kage: unknown command `" << name << "`" << kage::core::didYouMean(name, names)
              << "\n";
    return kExitUsage;
}
