#pragma once
// The paper's Figures 14-15 as gnuplot charts: per emotion, mean valence and arousal (bars with
// 95 % CI error bars) for each chunk x condition and all chunks pooled.
#include <filesystem>
#include <string>

namespace iamatree::study {

struct Design;
struct StudyAnalysis;

// Writes valence_arousal_<emotion>.{dat,gp,png,pdf} into out_dir. The images are drawn under
// temporary names and renamed only when complete (PNG ends with an IEND chunk, PDF with
// %%EOF): gnuplot exits 0 even when cairo fails to write.
void write_valence_arousal_charts(const Design& d, const StudyAnalysis& a,
                                  const std::filesystem::path& out_dir);

// True when the file is a complete PNG (last chunk IEND) / PDF (%%EOF in its last 1 KiB).
bool png_complete(const std::filesystem::path& file);
bool pdf_complete(const std::filesystem::path& file);

}  // namespace iamatree::study
