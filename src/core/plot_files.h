#pragma once
// Is a plot file gnuplot wrote complete? gnuplot exits 0 even when cairo fails to write (a full
// disk leaves empty or cut PNG/PDF files), so every plot is checked before its rename:
// a PNG must end with its IEND chunk, a PDF must have %%EOF in its last KiB.
#include <filesystem>

namespace iamatree {

bool png_complete(const std::filesystem::path& file);
bool pdf_complete(const std::filesystem::path& file);

}  // namespace iamatree
