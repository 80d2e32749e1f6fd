// The names of the temporary files of the StagedFile objects alive in the process, for
// remove_staged_files_now() (a signal handler's cleanup). Private to the periodic layer.
#pragma once

namespace floquet::detail {

// Records `name` before the file is created; returns the slot, or -1 when the table is full (that
// file is then not removed on a signal; the table holds far more than any command writes).
int register_staged_name(const char* name) noexcept;

// Forgets the slot once the temporary is renamed or removed; -1 is ignored.
void release_staged_name(int slot) noexcept;

}  // namespace floquet::detail
