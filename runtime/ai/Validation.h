#pragma once

#include "runtime/ai/Library.h"
#include "runtime/ai/SenseReactTable.h"
#include "runtime/core/Error.h"

#include <functional>
#include <string>

namespace kage::ai {

/** Finds the table a switch names; null (with a reason in `whyNot`) when there is none. */
using TableLookup =
    std::function<const SenseReactTable*(const std::string& tableName, std::string* whyNot)>;

/**
 * The static checks of one table, each finding located at the attribute it is about:
 * errors — unknown senses and states (with did-you-mean), reserved words used as entries,
 * duplicate entries, switches whose table is missing or declares no start state, unknown
 * defaults; warnings — pairs that can never fire (after `Default`, or repeating a sense
 * already tested in the entry), states unreachable from every declared default (a note
 * instead when the table declares none), `StatePrevious` where no previous state can exist.
 * The studio's SSMap editor and `kage validate` both call this.
 */
void validateTable(const SenseReactTable& table, const Library& library, const TableLookup& lookup,
                   core::Diagnostics& diagnostics);

/**
 * Loads one .ssmap file (schema included) and validates it with the built-in library,
 * resolving table switches among the .ssmap files in the same folder. `kage validate`
 * calls this for files whose root is <SSMap>.
 */
void checkTableFile(const std::string& path, core::Diagnostics& diagnostics);

} // namespace kage::ai
