// Wrench files: arbitrary planar wrench sets for the force-closure test (`fingergait fc
// --wrenches FILE`).
//
// The format: one wrench "fx fy tau" a line, three numbers separated by spaces or tabs
// (a line may end in "\r\n"); '#' starts a comment that runs to the end of the line;
// blank and comment-only lines are skipped. Every number is a whole std::from_chars
// decimal (no leading '+'), finite and within a double's range. Any finite magnitude is
// accepted: force closure is invariant under positive scaling of each wrench and is
// decided exactly (exact_sign.h), so no magnitude is absurd for it.
//
// Refused with InputError, one line naming the source, the line and the value: a line
// without exactly three fields, a field that is not a number, NaN, infinities and
// numbers beyond a double's range, control bytes (a binary file), text over 16 MiB, and
// a source that holds no wrench at all.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait {

// The wrenches of `text`; `source_name` names it in messages (e.g. "wrench file 'w.txt'"
// or "standard input"): "wrench file 'w.txt' line 3: expected three numbers …".
std::vector<Wrench> parse_wrenches(std::string_view text, const std::string& source_name);

// Reads the file at `path` and parses it as above, named "wrench file 'PATH'". A missing,
// unreadable or directory path is an InputError naming it.
std::vector<Wrench> read_wrenches(const std::string& path);

}  // namespace fingergait
