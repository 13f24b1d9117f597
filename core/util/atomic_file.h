#pragma once
// Atomic file writes: everything core writes goes to "<path>.tmp-XXXX" in the same folder, is
// flushed, and is renamed over <path> only when complete. A crash or an exception mid-write
// leaves the previous file untouched and no half-written file behind.
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace partscope {

// Calls write(stream) on a temporary file next to path, then renames it to path.
// Throws IoError (naming path) when the folder is not writable or the stream fails; rethrows
// whatever write throws after removing the temporary file.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                         bool binary = false);

// Convenience: writes the bytes of text atomically.
void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text);

// Reads a whole file into memory. Throws IoError naming the file.
std::string readFileToString(const std::filesystem::path& path);

// For caches: the file's bytes, or nullopt when it is missing or cannot be read (never throws
// for those; a cache miss is not an error).
std::optional<std::string> readFileIfPresent(const std::filesystem::path& path);

// True when a and b both exist and are the same file or folder (std::filesystem::equivalent);
// false when either is missing or cannot be inspected. Never throws. The guard of every "an
// output must not replace an input" check.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Creates an output folder and its parents (nothing to do when it is there). Throws IoError naming it.
void createOutputFolder(const std::filesystem::path& folder);

}  // namespace partscope
