#pragma once
// Which documented keys the parsers ask for, for the test that every entry
// of a key table is still read (a table entry no parser reads any more is
// documentation that drifted the other way).

#include <functional>
#include <string>

#include "runner/scenario/key_docs.h"

namespace testbed::runner {

/// Called with the table entry of every key a checking MapReader asks for;
/// an empty function (the default) records nothing. Not thread-safe: set it
/// only while no scenario is being loaded elsewhere.
void SetKeyReadObserver(std::function<void(const KeyTable&, const KeyDoc&)> observer);

}  // namespace testbed::runner
