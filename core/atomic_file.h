#pragma once
// Crash-safe file writing: a reader sees either the old file or the complete new one, never a torn one.
#include <functional>
#include <string>
#include <string_view>

namespace core {

// test hook: runs after the temporary file is written, fsynced and closed, just before the rename
using BeforeRenameHook = std::function<void(const std::string& temp_path)>;

// Writes bytes to ".<basename>.tmp.<pid>" in the target's folder, fsyncs it, renames it over path and
// fsyncs the folder. On failure removes the temporary file and throws core::InputError naming
// the path and the OS error.
void WriteFileAtomically(const std::string& path, std::string_view bytes,
                         const BeforeRenameHook& before_rename = {});

// Under MPI every rank runs the same command; only the output rank writes. With writes disabled,
// WriteFileAtomically (and the table writers built on it) do nothing. A switch of the process, not
// an object handed to every writer, because being the output rank is a property of the process: an
// MPI rank is one, and main sets the switch once, right after MPI starts.
void SetFileWritesEnabled(bool enabled);
bool FileWritesEnabled();

// The temporary name WriteFileAtomically uses for path in this process.
std::string TempPathFor(const std::string& path);
// removes the temporary files in `folder` (".NAME.tmp.PID") whose NAME is_target accepts and whose
// writer process is gone; a live writer's file is left alone. WriteFileAtomically calls it for its
// own target; a writer of many names (the checksum-named Q-table sidecars) calls it for all of them.
void RemoveStaleTempFiles(const std::string& folder, const std::function<bool(const std::string&)>& is_target);

// Whole file as bytes; throws core::InputError naming the path if it cannot be read.
std::string ReadFile(const std::string& path);

}  // namespace core
