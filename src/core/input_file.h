#pragma once
// Every input the program reads — motions, scenes, mappings, palettes, materials, masks,
// environment maps, calibrations, caches, marker sets, roles files, studies — must be a regular
// file. A FIFO blocks open() until a writer appears (for ever, in a batch job), a device can
// stream without end, and a directory or socket cannot be read as a file: each is refused at
// once with an input error (exit 2), "FILE: is a FIFO (expected a regular file)".
#include <cstddef>
#include <filesystem>
#include <string>

namespace iamatree {

// "is a FIFO (expected a regular file)" when `path` exists and is not a regular file, else "".
// For checks that report through their own located error (a scene key naming the file).
std::string irregular_file_problem(const std::filesystem::path& path);

// Throws the input error above when `path` exists and is not a regular file (symbolic links
// are followed). A missing file passes: the caller's own open reports it in its own words.
// For readers that open by name (OpenImageIO); it never opens the file.
void require_regular_file(const std::filesystem::path& path);

// Reads a whole regular file. Checks with stat() before opening, then opens with O_NONBLOCK
// (so even a FIFO swapped in after the check cannot block) and checks again with fstat() on
// the open descriptor, which closes the race. Refuses files larger than max_bytes before
// allocating. Throws an input error naming the file on any failure.
std::string read_regular_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace iamatree
