#pragma once

#include <string>
#include <string_view>

namespace ob {

//! Creates `path` and its missing parents. A folder that cannot be created there (a file in the
//! way, no permission, /proc) is bad input: UserError `PATH: cannot create the output folder:
//! REASON`, one line. Use it instead of std::filesystem::create_directories for any folder the
//! user named, whose filesystem_error would otherwise reach the CLI as an internal error.
void createOutputFolder(const std::string& path);

//! The check of every command that writes into a folder the user names (--out, --pcd): the
//! folder must not exist or be empty, else UserError `PATH: already exists and is not an empty
//! folder (expected a new output folder)`, one line (the CLI exits 2).
void expectNewOutputFolder(const std::string& path);

//! Writes `content` to `path` atomically: a temporary file in the same folder, flushed and
//! renamed over `path`. A killed process leaves either the old file or the new one, never half a
//! file. Creates missing parent folders. A folder or file that cannot be created there (a file in
//! the way, no permission, /proc) throws UserError naming the path; a failed write or sync throws
//! std::runtime_error.
void writeFileAtomic(const std::string& path, std::string_view content);

//! Appends one line (a '\n' is added) to `path` with a single write(2) on an O_APPEND descriptor,
//! then fsync: concurrent appenders never interleave inside a line, and a crash loses at most
//! the line being written. Used for runs.jsonl. Errors as for writeFileAtomic.
void appendLineAtomic(const std::string& path, std::string_view line);

//! Reads a whole file; throws UserError naming the path when it cannot be opened.
std::string readFile(const std::string& path);

}  // namespace ob
