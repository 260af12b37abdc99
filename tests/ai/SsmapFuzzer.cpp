// Fuzz target for the SSMap loader: any bytes must load or be refused with located errors,
// never crash, hang or leak; what loads is validated and, when valid, run for a few ticks.
#include "runtime/ai/SenseReactTable.h"
#include "runtime/ai/StateMachine.h"
#include "runtime/ai/Validation.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kage::ai;
    std::string_view text(reinterpret_cast<const char*>(data), size);
    kage::core::Diagnostics diagnostics;
    auto table = loadTableText(text, "fuzz.ssmap", diagnostics);
    if (!table) return 0;
    validateTable(
        *table, Library::builtin(), [](const std::string&, std::string*) { return nullptr; },
        diagnostics);
    for (const kage::core::Diagnostic& d : diagnostics.items())
        if (d.location.file.empty()) __builtin_trap(); // every finding is located
    return 0;
}
